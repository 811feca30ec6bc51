#include "app/cli/cli.h"

int main(int argc, char** argv) {
  return vdt::runCli(argc, argv);
}
