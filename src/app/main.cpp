#include "cli.h"

int main(int argc, char** argv) {
  return vdt::runCli(argc, argv);
}
