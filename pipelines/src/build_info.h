#pragma once
// what the build knows about itself (defined by pipelines/CMakeLists.txt)
namespace tcva::pipelines::build {
inline constexpr const char* kVersion = TCVA_VERSION;
inline constexpr const char* kSourceDir = TCVA_SOURCE_DIR;
// the commit HEAD pointed at when this binary was built (refreshed at every
// build, not only at configure time, so that provenance names the commit built)
const char* git_commit();
}  // namespace tcva::pipelines::build
