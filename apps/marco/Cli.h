// SPDX-License-Identifier: BSD-3-Clause
// What every subcommand of `marco` shares beyond the tools' common command line.
#pragma once

#include "CommandLine.h"

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace marco::cli
{
/** Refuses, before any work, an image output the tool cannot write: an extension other than
 *  .png, .jpg, .jpeg, .bmp, .tif or .tiff, a folder, or one of the inputs (compared as files).
 *  Throws core::InputError naming the flag. */
void checkImageOutput(const std::string& path, const std::string& flag,
                      const std::vector<std::string>& inputs);

/** s ends in suffix, letters compared without case (".PNG" ends in ".png"). */
bool endsWithNoCase(const std::string& s, const std::string& suffix);

/** "WIDTHxHEIGHT" in pixels, each 1 to 20000. Throws core::InputError naming the flag. */
std::pair<int, int> parseImageSize(const std::string& text, const std::string& flag);

// ---- subcommands (one file each) ----
int mapInfo(const Invocation& inv);
int mapCheck(const Invocation& inv);
int mapRender(const Invocation& inv);
int mapConvert(const Invocation& inv);
int mapBuild(const Invocation& inv);
int configWrite(const Invocation& inv);
int benchMap(const Invocation& inv);
int benchRos(const Invocation& inv);
int plan(const Invocation& inv);
int benchPlan(const Invocation& inv);
int benchSim(const Invocation& inv);
int benchFollow(const Invocation& inv);
int benchSession(const Invocation& inv);
int record(const Invocation& inv);
int replay(const Invocation& inv);
int run(const Invocation& inv);
int camera(const Invocation& inv);
int benchCamera(const Invocation& inv);
int ptu(const Invocation& inv);
int benchHead(const Invocation& inv);
int benchRender(const Invocation& inv);
int benchLocalize(const Invocation& inv);
int localizeRawlog(const Invocation& inv);
int benchMapping(const Invocation& inv);
/** The sonar mapping benchmark's table (marco bench mapping), for seeds 1 to seeds. */
void benchMappingTable(std::ostream& o, int seeds);

}  // namespace marco::cli
