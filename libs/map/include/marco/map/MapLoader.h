// SPDX-License-Identifier: BSD-3-Clause
// One entry point for every map format: tells the format apart, loads, and returns a value.
#pragma once

#include <marco/core/Diagnostic.h>
#include <marco/map/GridFiles.h>
#include <marco/map/World.h>

#include <optional>
#include <string>

namespace marco::map
{
struct LoadOptions
{
    ImageImportParams image;  //!< used only for plain images
};

/** The outcome of loading a map: a world, or the first error ("file:line: message"); any
 *  warnings either way. Nothing half-loaded is ever returned. */
struct LoadResult
{
    std::optional<World> world;
    std::optional<core::Diagnostic> error;
    core::Diagnostics warnings;

    bool ok() const { return world.has_value(); }
};

/** The format of a file, by extension and, for .map files, by content (ARIA maps start
 *  with "2D-Map"). Throws core::InputError for a missing file or an unknown extension. */
MapFormat detectFormat(const std::string& path);

/** Loads any supported map. Never throws for bad input: the error is in the result. */
LoadResult loadMap(const std::string& path, const LoadOptions& options = {});

/** As loadMap, but throws core::InputError on bad input. */
World loadMapOrThrow(const std::string& path, const LoadOptions& options,
                     core::Diagnostics& warnings);

}  // namespace marco::map
