# The experiments layer (docs/architecture.md): what a researcher runs on top of the engine —
# design jobs and their run ledger, studies (files, checks, schedule, records, loader, runner),
# report tables, and the design and C-Human session records. Qt-free, as core, tasks and
# simulation are: the automode CLI on a cluster node is built from these alone.
file(GLOB_RECURSE EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(automode_experiments STATIC ${EXPERIMENTS_SOURCES})
target_link_libraries(automode_experiments PUBLIC automode_simulation PRIVATE nlohmann_json::nlohmann_json)
