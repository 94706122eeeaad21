# Command line: main.cpp dispatches, one file per subcommand.
set(HILLSHADOW_CLI_SOURCES
  src/cli/main.cpp
  src/cli/invocation.cpp
  src/cli/legacy_spellings.cpp
  src/cli/common_options.cpp
  src/cli/tile_context.cpp
  src/cli/progress.cpp
  src/cli/sun_options.cpp
  src/cli/mask.cpp
  src/cli/relief.cpp
  src/cli/series_plan.cpp
  src/cli/series.cpp
  src/cli/sun.cpp
  src/cli/info.cpp
  src/cli/devices.cpp
)
