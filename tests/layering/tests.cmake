# The library's layers: every include goes down a layer (or stays in its own) and closes no
# cycle; the checker itself must catch a planted upward include and a planted cycle.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "layering: derive's includes go down the layers, with no cycle"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME "layering: the check fails on a planted upward include and a planted cycle"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/test_check_layers.py ${PROJECT_SOURCE_DIR})
