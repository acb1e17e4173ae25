# cmake -DVALIDATOR=glslangValidator -DSTAGE=frag -DFILE=expanded.glsl [-DVARIANTS=KIND] -P ValidateStage.cmake
#
# Runs glslangValidator on one expanded stage, once per program variant the viewer
# compiles it in. VARIANTS names them: `wedge_term` for a stage that includes
# wedge_term.glsl (viewer/passes/wedge_term_programs.h: every light shape with every
# coverage mode), `planar_clip` for planar_clip.frag.glsl (uniform and textured lights),
# anything else for a stage compiled as it is.
if(VARIANTS STREQUAL "wedge_term")
  set(variants)
  foreach(shape 0 1)            # interface.def [light_shape]
    foreach(mode 0 1 2 3 4 5)   # interface.def [coverage]
      list(APPEND variants "-DWEDGE_LIGHT_SHAPE=${shape}|-DWEDGE_COVERAGE_MODE=${mode}")
    endforeach()
  endforeach()
elseif(VARIANTS STREQUAL "planar_clip")
  set(variants "-DPLANAR_CLIP_UNIFORM_LIGHT=1" "-DPLANAR_CLIP_UNIFORM_LIGHT=0")
else()
  set(variants "none")
endif()
foreach(variant ${variants})
  set(defines "")  # glslangValidator takes -D only when it links (-l)
  if(NOT variant STREQUAL "none")
    string(REPLACE "|" ";" defines "-l|${variant}")
  endif()
  execute_process(COMMAND ${VALIDATOR} -S ${STAGE} ${defines} ${FILE}
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${FILE} (${variant}):\n${output}")
  endif()
endforeach()
