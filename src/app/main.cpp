#include "app/cli/cli.h"
#include "core/base/thread_limit.h"

int main(int argc, char** argv) {
  const auto limit = vdt::threadLimitFromEnvironment(); // VDT_TBB_THREADS, for the whole run
  return vdt::runCli(argc, argv);
}
