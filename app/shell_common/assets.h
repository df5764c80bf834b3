#pragma once
// Finding the bundled assets: beside the executable's build tree first (so a
// moved checkout works), then the source folder the build came from.
#include <string>

namespace haulpath::shell {

// Path of the demo project, or "" when it cannot be found.
std::string demoProjectPath();

}  // namespace haulpath::shell
