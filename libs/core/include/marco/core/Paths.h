// SPDX-License-Identifier: BSD-3-Clause
// File names compared as files, not as text; the project's data files found where the
// program is installed.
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

/** A file or folder of the project's data (`folder` "maps", "config", "activities"; `relative`
 *  inside it, or empty for the folder): under the prefix the running program is installed in,
 *  <prefix>/share/marco/<folder>/<relative> for a program in <prefix>/bin, when that exists;
 *  else in the tree the program was built from, <built_folder>/<relative> (`built_folder`: the
 *  folder's path in the source tree, known when it was compiled). */
std::string dataPath(const std::string& folder, const std::string& relative,
                     const std::string& built_folder);

}  // namespace marco::core
