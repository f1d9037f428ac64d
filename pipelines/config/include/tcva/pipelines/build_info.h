#pragma once
// what the build knows about itself (written at every build by
// cmake/git_commit.cmake from pipelines/config/src/build_info.cpp.in)
namespace tcva::pipelines::build {
const char* version();  // the project's version
// the commit HEAD pointed at when this binary was built (refreshed at every
// build, not only at configure time, so that provenance names the commit built)
const char* git_commit();
const char* source_dir();  // the source tree it was built from
}  // namespace tcva::pipelines::build
