# Command line: main.cpp dispatches, one file per subcommand.
set(HILLSHADOW_CLI_SOURCES
  src/cli/main.cpp
)
