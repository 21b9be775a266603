#include "app/cli/cli.hpp"

int main(int argc, char** argv) { return knot::app::runCli(argc, argv); }
