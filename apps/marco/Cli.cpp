// SPDX-License-Identifier: BSD-3-Clause
#include "Cli.h"

#include <marco/core/Diagnostic.h>
#include <tclap/CmdLine.h>

#include <iostream>
#include <new>

namespace marco::cli
{
bool parse(TCLAP::CmdLine& cmd, const Invocation& inv, int& exit_code)
{
    cmd.setExceptionHandling(false);
    std::vector<std::string> argv;
    argv.push_back(inv.name);
    argv.insert(argv.end(), inv.args.begin(), inv.args.end());
    try
    {
        cmd.parse(argv);
        return true;
    }
    catch (const TCLAP::ExitException& e)
    {
        exit_code = e.getExitStatus();  // --help or --version
    }
    catch (const TCLAP::ArgException& e)
    {
        inv.err << inv.name << ": " << e.error();
        if (!e.argId().empty() && e.argId() != " ")
        {
            inv.err << " (" << e.argId() << ")";
        }
        inv.err << "\nTry '" << inv.name << " --help'.\n";
        exit_code = kBadInput;
    }
    return false;
}

int reportException(const Invocation& inv)
{
    try
    {
        throw;
    }
    catch (const core::InputError& e)
    {
        inv.err << e.diagnostic().str() << "\n";
        return kBadInput;
    }
    catch (const std::bad_alloc&)
    {
        inv.err << inv.name << ": not enough memory\n";
        return kFailure;
    }
    catch (const std::exception& e)
    {
        inv.err << inv.name << ": " << e.what() << "\n";
        return kFailure;
    }
    catch (...)
    {
        inv.err << inv.name << ": unexpected error\n";
        return kFailure;
    }
}

}  // namespace marco::cli
