file(GLOB PNEUMAP_CLASSIFIER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pneumap_classifiers STATIC ${PNEUMAP_CLASSIFIER_SOURCES})
target_include_directories(pneumap_classifiers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pneumap_classifiers PUBLIC fmt::fmt)
