# ctest driver: runs Doxygen on the SDK's headers (sdk/doc/Doxyfile.in, as the target
# api_reference does) and checks the reference has the pages a pack author needs.
# cmake -DDOXYGEN=<doxygen> -DDOXYFILE=<configured Doxyfile> -DOUT=<its OUTPUT_DIRECTORY> -P ...
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${rc}): ${err}")
endif()
file(GLOB_RECURSE pages "${OUT}/html/*.html")
list(LENGTH pages count)
foreach(needed classmorphomap_1_1GMap.html classmorphomap_1_1Clusters.html traversal_8hpp.html
               classmorphomap_1_1TopologyStamp.html index.html)
  if(NOT EXISTS "${OUT}/html/${needed}")
    message(FATAL_ERROR "the API reference (${count} pages in ${OUT}/html) has no ${needed}")
  endif()
endforeach()
file(READ "${OUT}/html/classmorphomap_1_1GMap.html" gmap)
foreach(member unsew is_free alpha changes_since)
  if(NOT gmap MATCHES "${member}")
    message(FATAL_ERROR "the GMap page does not document ${member}")
  endif()
endforeach()
message(STATUS "API reference: ${count} pages, GMap, Clusters, traversals and TopologyStamp in it")
