# `make doc`: the tutorial steps rendered as pages (tutorial_page.py: introduction,
# commented program, results, plain program), then doxygen on them and include/ifem/.
# Doxygen's warnings fail the target (WARN_AS_ERROR = FAIL_ON_WARNINGS).
file(GLOB _steps LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/examples/step-*)
set(_pages "")
set(_images "")
foreach(_step ${_steps})
  if(IS_DIRECTORY ${_step})
    get_filename_component(_name ${_step} NAME)
    set(_page ${CMAKE_CURRENT_BINARY_DIR}/pages/${_name}.md)
    add_custom_command(OUTPUT ${_page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/pages
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_page.py ${_step} ${_page}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_page.py ${_step}/${_name}.cc
              ${_step}/doc/intro.dox ${_step}/doc/results.dox
      COMMENT "doc: the tutorial page of ${_name}")
    list(APPEND _pages ${_page})
    list(APPEND _images ${_step}/doc)
  endif()
endforeach()
string(REPLACE ";" " " IFEM_TUTORIAL_PAGES "${_pages}")
string(REPLACE ";" " " IFEM_TUTORIAL_IMAGES "${_images}")
set(IFEM_DOC_OUTPUT ${CMAKE_BINARY_DIR}/doc)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(doc
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  DEPENDS ${_pages}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "doc: doxygen, HTML in ${IFEM_DOC_OUTPUT}/html/index.html")
