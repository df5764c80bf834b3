#pragma once
// Finding the bundled assets: beside the executable's build tree first (so a
// moved checkout works), then the source folder the build came from.
#include <string>

namespace haulpath::shell {

// Path of the demo project, or "" when it cannot be found.
std::string demoProjectPath();
// haulpath-cli beside the running program (both are built into one folder),
// or "" when it is not there.
std::string cliPath();

}  // namespace haulpath::shell
