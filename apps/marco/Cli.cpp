// SPDX-License-Identifier: BSD-3-Clause
#include "Cli.h"

#include <marco/core/Diagnostic.h>
#include <marco/core/Paths.h>
#include <marco/render/MapCanvas.h>

#include <filesystem>

namespace marco::cli
{
void checkImageOutput(const std::string& path, const std::string& flag,
                      const std::vector<std::string>& inputs)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec) || fs::path(path).filename().empty())
    {
        throw core::InputError("", 0, flag + " '" + path + "' is a folder: give a file name");
    }
    if (!render::isSupportedImageExtension(path))
    {
        throw core::InputError("", 0, flag + " " + render::unsupportedImageMessage(path));
    }
    for (const auto& input : inputs)
    {
        if (core::samePath(path, input))
        {
            throw core::InputError(
                "", 0, flag + " '" + path + "' is an input: writing it would destroy it");
        }
    }
}

}  // namespace marco::cli
