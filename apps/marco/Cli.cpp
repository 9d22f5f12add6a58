// SPDX-License-Identifier: BSD-3-Clause
#include "Cli.h"

#include <marco/core/Diagnostic.h>
#include <marco/core/Paths.h>
#include <marco/core/TextParse.h>
#include <marco/render/MapCanvas.h>

#include <algorithm>
#include <cctype>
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

bool endsWithNoCase(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() && std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                                                   [](unsigned char a, unsigned char b)
                                                   { return std::tolower(a) == std::tolower(b); });
}

std::pair<int, int> parseImageSize(const std::string& text, const std::string& flag)
{
    const auto x = text.find_first_of("xX");
    const auto w = core::parseInt(std::string_view(text).substr(0, x));
    const auto h = x == std::string::npos ? std::nullopt
                                          : core::parseInt(std::string_view(text).substr(x + 1));
    if (!w || !h || *w <= 0 || *h <= 0 || *w > 20000 || *h > 20000)
    {
        throw core::InputError("", 0,
                               flag + " " + core::quoteForMessage(text) +
                                   ": write WIDTHxHEIGHT in pixels (1 to 20000), for example "
                                   "1024x768");
    }
    return {static_cast<int>(*w), static_cast<int>(*h)};
}

}  // namespace marco::cli
