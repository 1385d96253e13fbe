# pytest from Debian's python3-pytest on Debian's /usr/bin/python3, against the package
# in build/python. One ctest test per file, so the suites run side by side and a failure
# names its area. -p no:cacheprovider and no bytecode: nothing written into the source tree.
# tests/python/conftest.py fails a session that skipped anything.
set(suites
  python_model:test_model.py
  python_data:test_data.py
  python_run:test_run.py
  python_controller:test_controller.py
  python_env:test_env.py
  python_examples:test_examples.py
  python_campaign:test_campaign.py
  python_in_use:test_in_use.py
  python_signals:test_signals.py
  python_faults:test_faults.py
  python_restore_fuzz:test_restore_fuzz.py
  python_state:test_state.py
  python_api:test_api.py
  python_paths:test_paths.py)
# gymnasium's env checker, only where gymnasium can be imported (it is not in Debian 12):
# elsewhere the suite is not registered at all, so nothing skipped is counted as passing
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import gymnasium" RESULT_VARIABLE gymnasium_missing
                OUTPUT_QUIET ERROR_QUIET)
if(gymnasium_missing EQUAL 0)
  list(APPEND suites python_gymnasium:test_gymnasium.py)
else()
  message(STATUS "gymnasium is not importable by ${Python3_EXECUTABLE}: python_gymnasium (env_checker) not run")
endif()
foreach(suite ${suites})
  string(REPLACE ":" ";" parts ${suite})
  list(GET parts 0 name)
  list(GET parts 1 file)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${HEAVESIM_PYTHON_DIR};TMPDIR=${HEAVESIM_TEST_TMPDIR};HEAVESIM_BINARY=${CMAKE_BINARY_DIR}/heavesim;MPLBACKEND=Agg")
endforeach()
