# The course (course/README.md): every lesson's commands run and their output is compared with the lesson text
# (course/tools/check_lessons.py), one test per lesson found by the glob, so a new lesson needs no CMake edit
# (re-run cmake: CONFIGURE_DEPENDS does it at the next build). course.lesson.<slug> for course/lessons/NN-<slug>.md.
file(GLOB GP_COURSE_LESSONS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/course/lessons/*.md)
foreach(lesson ${GP_COURSE_LESSONS})
  get_filename_component(stem ${lesson} NAME_WE)
  string(REGEX REPLACE "^[0-9]+-" "" slug ${stem})
  add_test(NAME course.lesson.${slug}
    COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 ${GRAINPROOF_PYTHON}
            ${PROJECT_SOURCE_DIR}/course/tools/check_lessons.py --grainproof $<TARGET_FILE:grainproof>
            --lesson ${lesson} --work ${CMAKE_CURRENT_BINARY_DIR}/lessons)
  set_tests_properties(course.lesson.${slug} PROPERTIES LABELS quick TIMEOUT 1500)
endforeach()
# The index links every lesson and every link in it exists.
add_test(NAME course.index
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 ${GRAINPROOF_PYTHON}
          ${PROJECT_SOURCE_DIR}/course/tools/check_lessons.py --grainproof $<TARGET_FILE:grainproof> --index-only)
set_tests_properties(course.index PROPERTIES LABELS quick TIMEOUT 60)
# A checker that cannot fail proves nothing: planted wrong output lines, exit statuses, missing files and typed numbers.
add_test(NAME course.checker_fails
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 ${GRAINPROOF_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/check_checker.py $<TARGET_FILE:grainproof> ${CMAKE_CURRENT_BINARY_DIR}/checker)
set_tests_properties(course.checker_fails PROPERTIES LABELS quick TIMEOUT 300)
# The PDF version (course/tools/md2tex.py) compiles as the reports' LaTeX does (tests/report/latex_check.sh).
add_test(NAME course.pdf_compiles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pdf_compiles.sh ${GRAINPROOF_PYTHON} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pdf)
set_tests_properties(course.pdf_compiles PROPERTIES LABELS quick TIMEOUT 600 SKIP_RETURN_CODE 77)
