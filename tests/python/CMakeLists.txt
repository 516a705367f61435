# The Python module (python/): its unit tests, and the examples in their quick modes, run by the
# interpreter the module was built for, with the build's package first on PYTHONPATH.
if(NOT TARGET gfo_python)
  return()
endif()
add_test(NAME python_gfobench
  COMMAND ${GFO_PYTHON_INTERPRETER} -m unittest -v test_gfobench
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# Result sets as data frames, the analysis, plots and the report (pandas, matplotlib, gnuplot).
add_test(NAME python_results
  COMMAND ${GFO_PYTHON_INTERPRETER} -m unittest -v test_results
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# The SciPy example with its HTML report (gnuplot).
add_test(NAME python_example_scipy
  COMMAND ${GFO_PYTHON_INTERPRETER} ${PROJECT_SOURCE_DIR}/examples/python/benchmark_scipy.py
    --quick --report --out ${CMAKE_CURRENT_BINARY_DIR}/python_example_scipy)
set_tests_properties(python_gfobench python_results python_example_scipy PROPERTIES
  ENVIRONMENT "PYTHONPATH=${GFO_PYTHON_PATH};GFOBENCH_PROGRAM=$<TARGET_FILE:gfobench>;PYTHONDONTWRITEBYTECODE=1")
# A rerun of the example resumes its journal: start it afresh each time.
add_test(NAME python_example_scipy_clean
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/python_example_scipy)
set_tests_properties(python_example_scipy_clean PROPERTIES FIXTURES_SETUP python_example_out)
set_tests_properties(python_example_scipy PROPERTIES FIXTURES_REQUIRED python_example_out)
# The notebook example (numpy CMA-ES against cmaes and ga on BBOB f1-f24, 5-D), quick mode:
# it exits 1 unless every trial ran and its ECDF figure was written.
add_test(NAME python_example_bbob_notebook
  COMMAND ${GFO_PYTHON_INTERPRETER} ${PROJECT_SOURCE_DIR}/examples/python/bbob_notebook.py
    --quick --out ${CMAKE_CURRENT_BINARY_DIR}/python_example_bbob_notebook)
add_test(NAME python_example_bbob_notebook_clean
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/python_example_bbob_notebook)
set_tests_properties(python_example_bbob_notebook_clean PROPERTIES
  FIXTURES_SETUP python_notebook_out)
set_tests_properties(python_example_bbob_notebook PROPERTIES
  FIXTURES_REQUIRED python_notebook_out
  ENVIRONMENT "PYTHONPATH=${GFO_PYTHON_PATH};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
# The package as pip builds it: pip install . into a fresh venv, the Python suite against the
# installed package, pip wheel . into a second venv (pip_install_test.sh). It links this tree's
# library (installed into a prefix, as install_and_use_package does: one at a time, both write
# install_manifest.txt) and compiles only the module, through ccache.
if(GFO_INSTALL AND TARGET gfobench)
  add_test(NAME python_pip_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_test.sh ${PROJECT_BINARY_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/python_pip_install)
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 1200 LABELS pip
    RESOURCE_LOCK gfo_install_tree)
endif()
