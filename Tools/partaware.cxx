// partaware: the command-line tool of PartAware. `partaware --help` lists the commands;
// `partaware COMMAND --help` gives the options of one. Exit codes: 0 success, 1 failure of the
// computation or of an input/output file, 2 a usage error (unknown command or option, bad value).
#include "PartAwareCommands.h"

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  return partaware::tool::Main(argc, argv);
}
