# cmake -DVALIDATOR=glslangValidator -DSTAGE=frag -DFILE=expanded.glsl [-DVARIANTS=ON] -P ValidateStage.cmake
#
# Runs glslangValidator on one expanded stage. With VARIANTS, the stage includes
# wedge_term.glsl and is validated once per program variant the viewer compiles
# (viewer/methods/wedge_term_programs.h): every light shape with every coverage mode.
if(VARIANTS)
  set(shapes 0 1)           # interface.def [light_shape]
  set(modes 0 1 2 3 4 5)    # interface.def [coverage]
else()
  set(shapes none)
  set(modes none)
endif()
foreach(shape ${shapes})
  foreach(mode ${modes})
    set(defines "")
    if(VARIANTS)
      set(defines -l -DWEDGE_LIGHT_SHAPE=${shape} -DWEDGE_COVERAGE_MODE=${mode})
    endif()
    execute_process(COMMAND ${VALIDATOR} -S ${STAGE} ${defines} ${FILE}
                    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "${FILE} (light shape ${shape}, coverage mode ${mode}):\n${output}")
    endif()
  endforeach()
endforeach()
