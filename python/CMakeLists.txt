# The Python module `aip`: _aip (pybind11, over pipeline::Compilation) and the package aip/ that
# gives it its Pythonic face. In the build tree it is assembled in build/python/aip; installed,
# under PREFIX/lib/python3/dist-packages/aip (Debian's folder for Python 3 packages).
set(AIP_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
pybind11_add_module(_aip MODULE module.cpp)
target_link_libraries(_aip PRIVATE aip::aip aip::warnings)
set_target_properties(_aip PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AIP_PYTHON_DIR}/aip)
# pybind11's headers are not ours to keep warning-free.
target_include_directories(_aip SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
add_custom_command(TARGET _aip POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/aip/__init__.py ${AIP_PYTHON_DIR}/aip/__init__.py)
set(AIP_PYTHON_INSTALL_DIR lib/python3/dist-packages/aip)
install(TARGETS _aip LIBRARY DESTINATION ${AIP_PYTHON_INSTALL_DIR})
install(FILES aip/__init__.py DESTINATION ${AIP_PYTHON_INSTALL_DIR})
