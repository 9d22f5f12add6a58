// SPDX-License-Identifier: BSD-3-Clause
// File names compared as files, not as text.
#pragma once

#include <filesystem>
#include <string>

namespace marco::core
{
/** The file a name denotes, whatever its spelling: absolute, with ./, ../ and symbolic links
 *  resolved as far as the path exists (std::filesystem::weakly_canonical). Never throws. */
std::filesystem::path canonicalPath(const std::string& path);

/** True when a and b name the same file (either may not exist yet). */
bool samePath(const std::string& a, const std::string& b);

}  // namespace marco::core
