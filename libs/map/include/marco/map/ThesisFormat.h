// SPDX-License-Identifier: BSD-3-Clause
// The thesis' world (.map) and object (.dat) files [4.2.2].
//
// World file (mm, degrees; '#' starts a comment; blank lines are ignored):
//     N                  number of object references that follow
//     contour            the room outline: a name only
//     cabinet 1200 3400 90
//     1000 1000 90       robot start pose: x y heading
// Object file (objects/<name>.dat next to the world file; Objetos/ is accepted too):
//     cabinet            name
//     002                code: 001 outline (absolute points), 002 fixed, 003 movable
//     4                  number of points
//     (0,0) ...          one point per line, in the object's own frame
#pragma once

#include <marco/core/Diagnostic.h>
#include <marco/map/World.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace marco::map
{
/** An object file found for a name written in a world file. */
struct ObjectFile
{
    std::string path;
    std::string text;
};

/** Finds the object file for a name; on failure returns nullopt and appends the paths it
 *  tried to looked_for, so the error can tell the user where to put the file. */
using ObjectResolver = std::function<std::optional<ObjectFile>(
    const std::string& name, std::vector<std::string>& looked_for)>;

/** Looks in objects/, Objetos/ and objetos/ next to the world file, appending ".dat". */
ObjectResolver objectFolderResolver(const std::string& world_path);

/** Parses an object file. Throws core::InputError ("path:line: message") on bad input. */
MapObject parseThesisObject(std::string_view text, const std::string& path,
                            core::Diagnostics& warnings);

/** Parses a world file, loading every object it names through the resolver. Throws
 *  core::InputError naming the file and line of the first problem. */
World parseThesisWorld(std::string_view text, const std::string& path,
                       const ObjectResolver& resolver, core::Diagnostics& warnings);

/** The text of an object file for o (mm, one point per line). */
std::string thesisObjectText(const MapObject& o);

/** A world as the thesis files: the world text and, per distinct object, its file stem and
 *  text. Throws std::invalid_argument when the world holds what the format cannot express
 *  (a raster layer, lines or points). */
struct ThesisFiles
{
    std::string world_text;
    std::vector<std::pair<std::string, std::string>> objects;  //!< file stem, .dat text
};
ThesisFiles thesisFiles(const World& world);

/** Writes world_path and objects/<stem>.dat beside it. */
void writeThesisWorld(const World& world, const std::string& world_path);

}  // namespace marco::map
