# Writes the study pages (error-vs-runtime, lammps-crosscheck, scale-walls) with `grainproof report --studies` from
# the data kept under reports/data/<study>/ and the committed theory.json, and requires the committed pages'
# bytes: the studies emit data, the one report writer makes their pages (studies/README.md).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/out)
file(WRITE ${WORK}/no-cases.json "[]\n")
execute_process(COMMAND ${GRAINPROOF} report --results ${WORK}/no-cases.json --out ${WORK}/out --theory ${REPORTS}/theory.json
                        --studies ${REPORTS}/data --no-plot
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "grainproof report failed with exit code ${rc}: ${err}")
endif()
foreach(page error-vs-runtime lammps-crosscheck scale-walls)
  foreach(ext md tex)
    if(NOT EXISTS ${WORK}/out/${page}.${ext})
      message(FATAL_ERROR "grainproof report wrote no ${page}.${ext} from ${REPORTS}/data/${page}/")
    endif()
    file(SHA256 ${WORK}/out/${page}.${ext} h1)
    file(SHA256 ${REPORTS}/${page}.${ext} h2)
    if(NOT h1 STREQUAL h2)
      message(FATAL_ERROR "${page}.${ext} from the kept data differs from reports/${page}.${ext} (diff ${WORK}/out/${page}.${ext} ${REPORTS}/${page}.${ext})")
    endif()
  endforeach()
endforeach()
message(STATUS "the 3 study pages (.md, .tex) equal the committed ones")
