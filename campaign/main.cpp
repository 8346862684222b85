#include "campaign/cli.hpp"

int main(int argc, char** argv) { return fracsph::campaign::run_cli(argc, argv); }
