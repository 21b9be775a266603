# Fails if any file under DIR (app/) includes a header of core's layouts, lifts,
# certificates, ALIGN or motion planning, or calls one of their functions: the front ends
# build everything through core/pipeline/pipeline.hpp (docs/architecture.md).
file(GLOB_RECURSE files ${DIR}/*.hpp ${DIR}/*.cpp)
set(headers "core/diagram/(layout_balanced|layout_paper|layout_compact|certificate|lift|planar_embedding)\\.hpp"
            "core/weave/align(_algorithm5)?\\.hpp"
            "core/motion/(motion_plan|motion_fold|motion_weave|motion_spread)\\.hpp")
set(calls "core::(layoutBalanced|layoutPaper|layoutCompact|layoutMinimal|relaxDiagram|certifyDiagram|certifyLift|liftPolygonal|liftSmooth|embedDiagram|alignDiagram|planMotion|certifyMotion|foldSliding|foldFixed|foldFixedCertified|weaveMotion|untangleMotion|untanglePullThrough|spreadLift|spreadAligned|cutAcuteCorners)[ \t]*\\(")
set(bad "")
foreach(f ${files})
  foreach(h ${headers})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"${h}\"")
    if(lines)
      list(APPEND bad "${f}: ${lines}")
    endif()
  endforeach()
  file(STRINGS ${f} lines REGEX "${calls}")
  if(lines)
    list(APPEND bad "${f}: ${lines}")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "app/ reaches past the pipeline into core's stages:\n${bad}")
endif()
list(LENGTH files n)
message(STATUS "app/ pipeline boundary ok (${n} files checked)")
