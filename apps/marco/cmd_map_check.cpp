// SPDX-License-Identifier: BSD-3-Clause
// marco map check FILE: exit 0 when the map is valid, 2 with "file:line: message" when not.
#include "Cli.h"
#include "MapOptions.h"

#include <iostream>

namespace marco::cli
{
int mapCheck(const Invocation& inv)
{
    return guarded(
        inv,
        [&]
        {
            TCLAP::CmdLine cmd(
                "Checks a map file: exit 0 when it is valid, 2 with 'file:line: message' "
                "when it is not. Warnings go to standard error.",
                ' ', MARCO_VERSION);
            TCLAP::UnlabeledValueArg<std::string> file("FILE", "Map file (any supported format)",
                                                       true, "", "FILE", cmd);
            MapOptions options(cmd, /*with_resolution=*/false);
            int code = kOk;
            if (!parse(cmd, inv, code))
            {
                return code;
            }
            options.resolve(inv);
            const map::World w = loadWorld(file.getValue(), options, inv);
            inv.out << file.getValue() << ": ok (" << map::formatName(w.format) << ")\n";
            return kOk;
        });
}

}  // namespace marco::cli
