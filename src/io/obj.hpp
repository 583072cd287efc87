// Wavefront OBJ/MTL through tinyobjloader: faces become polygons (or triangles with vertex
// normals when a 3-vertex face has `vn` indices), MTL materials map onto cb::Material (see
// docs/scene-format.md), and a camera and light are made up from the bounds (OBJ has neither).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace cb {

// `mtl_dir` is where `mtllib` files are looked up (the OBJ file's directory). Throws
// InputError "filename:line: message" for bad numbers, out-of-range indices, degenerate faces
// and missing material files.
Scene parse_obj(std::string_view text, const std::string& filename,
                const std::filesystem::path& mtl_dir);

}  // namespace cb
