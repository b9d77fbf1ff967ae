// Where a URDF's mesh file names point on disk (the search path of robot_model.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::model {

// Resolves a URDF mesh `filename` attribute to an existing absolute file.
//  - "package://NAME/rest": <root>/NAME/rest for each of `package_roots` in order, then
//    the folders above `urdf_dir` (the nearest ancestor named NAME gives <ancestor>/rest),
//    then each root of EYEHAND_PACKAGE_PATH, then of ROS_PACKAGE_PATH (colon-separated);
//    a root that itself is named NAME also matches (<root>/rest).
//  - "file:///abs/path" and absolute paths: as written.
//  - anything else: relative to `urdf_dir`.
// Throws std::runtime_error listing the places tried when no file exists there.
std::filesystem::path resolve_mesh_path(const std::string& filename,
                                        const std::filesystem::path& urdf_dir,
                                        const std::vector<std::filesystem::path>& package_roots);

}  // namespace eyehand::model
