// Finds and loads libvedute_image_oiio.so (OpenImageIO behind a C table) on
// the first image in a format other than PNG; never unloads it.
#pragma once

#include "image/oiio_module.hpp"

#include <string>

namespace vedute::image {

// The module's table. `what` names the file and the action ("a.tif: cannot
// write TIFF"); when the module cannot be loaded, throws vedute::Error
// "<what>: OpenImageIO support is missing (<dlerror's reason>)" with
// `exitCode`. Searched for, in order: $VEDUTE_IMAGE_OIIO_MODULE when set
// (only there), beside the executable, in ../lib/vedute beside it (an
// install), and where the build put it.
const VeduteOiioApi& oiioModule(const std::string& what, int exitCode);

// The module's file, or "" while it is not loaded.
std::string oiioModulePath();

}  // namespace vedute::image
