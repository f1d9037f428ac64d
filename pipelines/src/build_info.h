#pragma once
// what the build knows about itself (defined by pipelines/CMakeLists.txt)
namespace tcva::pipelines::build {
inline constexpr const char* kVersion = TCVA_VERSION;
inline constexpr const char* kGitCommit = TCVA_GIT_COMMIT;  // at CMake configure time
inline constexpr const char* kSourceDir = TCVA_SOURCE_DIR;
}  // namespace tcva::pipelines::build
