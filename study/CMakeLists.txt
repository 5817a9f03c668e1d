# study/: everything between the user's files and the engine.
#   input/   YAML reading with file:line:key errors, the scene's keys, resolving a scene, study files
#   run/     one scene's run, the study runner, progress, classifying a run's frames
#   output/  frames, gas, summary and ParaView writers; frames reading; query output
#   cli/     the `pneumap` command line, one file per command (built by the top-level CMakeLists)
file(GLOB_RECURSE PNEUMAP_STUDY_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/input/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp)
add_library(pneumap_study STATIC ${PNEUMAP_STUDY_SOURCES})
target_include_directories(pneumap_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pneumap_study PUBLIC pneumap_engine pneumap_db pneumap_classifiers yaml-cpp fmt::fmt)
