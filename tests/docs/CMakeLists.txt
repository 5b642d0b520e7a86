# docs/results.md is what docs/results/ assembles to, and the cheap parts of that data are
# what uuvsim gives today: the nominal runs of the paper and BlueROV2 scenarios (about 1 s)
# and one shard of each stored Monte-Carlo document (runs seeded by (seed, run index)).
# `python3 scripts/results.py --check` writes nothing; on failure it names the first stale
# line and the command that regenerates the file (`python3 scripts/results.py`).
# Standard-library Python only; skipped without an interpreter. find_program, not
# find_package(Python3), as in tests/sim: python/CMakeLists.txt chooses the module's
# interpreter later and must not find one already chosen here.
if(Python3_EXECUTABLE)
  set(_uuvtrack_docs_python ${Python3_EXECUTABLE})
elseif(EXISTS /usr/bin/python3)
  set(_uuvtrack_docs_python /usr/bin/python3)
else()
  find_program(_uuvtrack_docs_python NAMES python3 NO_CACHE)
endif()
if(_uuvtrack_docs_python)
  add_test(NAME docs_results_fresh
    COMMAND ${_uuvtrack_docs_python} ${PROJECT_SOURCE_DIR}/scripts/results.py --check
            --uuvsim $<TARGET_FILE:uuvsim>)
  set_tests_properties(docs_results_fresh PROPERTIES LABELS docs TIMEOUT 120)
else()
  message(STATUS "tests/docs: no python3 found, docs_results_fresh is not registered")
endif()
