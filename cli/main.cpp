// The fracsph executable.
#include "cli/cli.hpp"

int main(int argc, char** argv) { return fracsph::cli::run_cli(argc, argv); }
