# The tool's HTML report in a real headless browser (Debian's chromium): the page is
# self-contained, draws the mesh, and a click on a cell shows that cell's data.
# Invoked by ctest with -DTOOL=... -DCHROMIUM=... -DDATA=... -DWORK=...
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${TOOL}" "${DATA}/demo_box.off" -o "${WORK}/demo_box.ply" --html "${WORK}/demo_box.html" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the tool failed (${rc}): ${err}")
endif()
file(READ "${WORK}/demo_box.html" page)
# nothing loaded from elsewhere: no script, style sheet or image by address
if(page MATCHES "<(script|link|img)[^>]*(src|href)=")
  message(FATAL_ERROR "the page loads a file: it must embed everything")
endif()
# demo_box's B-rep: 6 planes, 12 fillets of radius 0.3, 8 corner blends
string(REGEX MATCHALL "<td>fillet</td><td>[^<]+</td><td>[0-9]+</td><td>[^<]+</td>" fillet_rows "${page}")
list(LENGTH fillet_rows nfillets)
if(NOT nfillets EQUAL 12)
  message(FATAL_ERROR "the cells table lists ${nfillets} fillets, the B-rep has 12")
endif()
foreach(row ${fillet_rows})
  string(REGEX REPLACE ".*<td>([^<]+)</td>$" "\\1" radius "${row}")
  if(radius LESS 0.27 OR radius GREATER 0.33)
    message(FATAL_ERROR "a fillet of radius 0.3 is listed with radius ${radius}: ${row}")
  endif()
endforeach()

# the page run: it renders, counts its drawn pixels, clicks the face patch facing the
# camera most, and writes what it saw into <body>
set(flags --headless=new --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader
          --window-size=1200,900 --user-data-dir=${WORK}/profile)
execute_process(COMMAND "${CHROMIUM}" ${flags} --dump-dom "file://${WORK}/demo_box.html#selftest"
                OUTPUT_VARIABLE dom ERROR_VARIABLE browser_log RESULT_VARIABLE rc TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromium failed (${rc}): ${browser_log}")
endif()
file(WRITE "${WORK}/dom.html" "${dom}")
string(REGEX MATCH "data-drawn-pixels=\"([0-9]+)\"" _ "${dom}")
set(drawn "${CMAKE_MATCH_1}")
if(drawn STREQUAL "" OR drawn LESS 20000)
  message(FATAL_ERROR "the view drew '${drawn}' pixels of the mesh (see ${WORK}/dom.html): not drawn")
endif()
string(REGEX MATCH "data-aimed-cell=\"(-?[0-9]+)\"" _ "${dom}")
set(aimed "${CMAKE_MATCH_1}")
string(REGEX MATCH "data-selected-cell=\"(-?[0-9]+)\"" _ "${dom}")
set(selected "${CMAKE_MATCH_1}")
if(aimed STREQUAL "" OR aimed LESS 0 OR NOT selected STREQUAL aimed)
  message(FATAL_ERROR "the click on cell '${aimed}' selected '${selected}'")
endif()
# its data: a face patch, whose neighbours are the 4 fillets around its plane
if(NOT dom MATCHES "<th>type</th><td>face patch</td>" OR NOT dom MATCHES "<th>area</th><td>[0-9]")
  message(FATAL_ERROR "the clicked cell's type and area are not shown (see ${WORK}/dom.html)")
endif()
string(REGEX MATCHALL "data-cell=\"[0-9]+\">[0-9]+: fillet</a>" neighbour_fillets "${dom}")
string(REGEX MATCHALL "data-cell=\"[0-9]+\">[0-9]+: [a-z ]+</a>" neighbours "${dom}")
list(LENGTH neighbour_fillets nf)
list(LENGTH neighbours nn)
if(NOT nf EQUAL 4 OR NOT nn EQUAL 4)
  message(FATAL_ERROR "a plane of the box has 4 fillets around it; the page lists ${nn} neighbours, ${nf} of them fillets")
endif()
# a picture for people, beside the test's outputs
execute_process(COMMAND "${CHROMIUM}" ${flags} "--screenshot=${WORK}/demo_box_html.png" "file://${WORK}/demo_box.html#selftest"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 120)
if(NOT EXISTS "${WORK}/demo_box_html.png")
  message(FATAL_ERROR "no screenshot")
endif()
message(STATUS "drawn pixels ${drawn}, clicked cell ${selected}")
