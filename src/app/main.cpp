#include "cli.h"
#include "core/thread_limit.h"

int main(int argc, char** argv) {
  const auto limit = vdt::threadLimitFromEnvironment(); // VDT_TBB_THREADS, for the whole run
  return vdt::runCli(argc, argv);
}
