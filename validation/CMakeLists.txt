# Every validation/NAME/check runs at CI size under the label `validation`.
file(GLOB cases LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${cases})
  # A case whose physics does not pass yet carries a KNOWN_FAILURE file saying why;
  # it stays runnable by hand but is not part of the suite that must pass.
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/check AND NOT EXISTS ${dir}/KNOWN_FAILURE)
    get_filename_component(name ${dir} NAME)
    # A check whose cases run side by side (its `--jobs N`) names N in ctest_jobs: CTest
    # then counts the test as N processors.
    set(jobs 1)
    set(job_args "")
    if(EXISTS ${dir}/ctest_jobs)
      file(READ ${dir}/ctest_jobs jobs)
      string(STRIP "${jobs}" jobs)
      set(job_args --jobs ${jobs})
    endif()
    add_test(NAME validation_${name}
             COMMAND ${dir}/check --out ${CMAKE_CURRENT_BINARY_DIR}/${name}
                     --perifrac $<TARGET_FILE:perifrac> ${job_args})
    set_tests_properties(validation_${name} PROPERTIES LABELS validation TIMEOUT 1500
                         ENVIRONMENT OMP_NUM_THREADS=1 PROCESSORS ${jobs})
  endif()
endforeach()
