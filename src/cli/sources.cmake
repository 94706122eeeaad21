# Command line: main.cpp dispatches, one file per subcommand.
set(HILLSHADOW_CLI_SOURCES
  src/cli/main.cpp
  src/cli/invocation.cpp
  src/cli/legacy_spellings.cpp
  src/cli/common_options.cpp
  src/cli/progress.cpp
  src/cli/mask.cpp
)
