# Qt widgets and painters; painters also render offscreen (PNG/SVG) for the CLI's report plots.
file(GLOB_RECURSE VIEWS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(automode_views STATIC ${VIEWS_SOURCES})
set_target_properties(automode_views PROPERTIES AUTOMOC ON)
target_link_libraries(automode_views PUBLIC automode_experiments Qt6::Widgets Qt6::Gui Qt6::Svg Qt6::SvgWidgets
                      PRIVATE PkgConfig::GRAPHVIZ nlohmann_json::nlohmann_json)
# Qt's headers dominate each file's compile time
target_precompile_headers(automode_views PRIVATE <QtWidgets> <QtGui> <QtSvg> <string> <vector>)
