// `knotbench --version`: the version and the git commit the binary was built from.
#include <string>

#include "app/cli/cli.hpp"
#include "knotbench_build_info.hpp"

namespace knot::app {

std::string versionText() {
  return std::string("knotbench ") + KNOTBENCH_VERSION + " (commit " + KNOTBENCH_GIT_COMMIT + ")\n";
}

}  // namespace knot::app
