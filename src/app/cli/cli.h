#pragma once
// The `vdt` command line (SPEC §3): subcommand parsing and dispatch.
// Exit codes: 0 success, 2 bad usage or bad input, 1 internal failure.
namespace vdt {

int runCli(int argc, char** argv);

} // namespace vdt
