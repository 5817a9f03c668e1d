file(GLOB PNEUMAP_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pneumap_reports STATIC ${PNEUMAP_REPORT_SOURCES})
target_include_directories(pneumap_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# pneumap_study: the stability map resolves the stored scenes (critical dt).
target_link_libraries(pneumap_reports PUBLIC pneumap_db pneumap_study yaml-cpp fmt::fmt)
