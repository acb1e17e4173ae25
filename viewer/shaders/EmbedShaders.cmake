# wedge_embed_shaders(TARGET NAME name STAGES files... [INCLUDE dirs...] [INTERFACE def]
#                     [DEPENDS files...])
#
# Expands and embeds GLSL stage files (NAME.STAGE.glsl) into a static library TARGET that
# exposes `${name}.h` (viewer/shaders/embed_shaders.py says what it holds). With INTERFACE,
# the shared-constant table also becomes `shader_interface.h` and `interface.glsl`.
# Under BUILD_TESTING every stage gets a ctest `Glslang.FILE` that runs glslangValidator
# on exactly the source GL will compile, in every variant it is compiled in
# (ValidateStage.cmake).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(BUILD_TESTING)
  find_program(WEDGE_GLSLANG_VALIDATOR glslangValidator)
  if(NOT WEDGE_GLSLANG_VALIDATOR)
    message(FATAL_ERROR "wedgebake's tests need glslangValidator (Debian package glslang-tools); run `make deps`.")
  endif()
endif()
set(WEDGE_EMBED_SHADERS_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_shaders.py)
set(WEDGE_VALIDATE_STAGE_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/ValidateStage.cmake)

function(wedge_embed_shaders target)
  cmake_parse_arguments(PARSE_ARGV 1 EMBED "" "NAME;INTERFACE" "STAGES;INCLUDE;DEPENDS")
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${EMBED_NAME})
  set(arguments --out ${out} --name ${EMBED_NAME})
  set(outputs ${out}/${EMBED_NAME}.h ${out}/${EMBED_NAME}.cpp)
  set(depends ${WEDGE_EMBED_SHADERS_SCRIPT} ${EMBED_DEPENDS})
  foreach(dir ${EMBED_INCLUDE})
    list(APPEND arguments --include ${dir})
    file(GLOB includes CONFIGURE_DEPENDS ${dir}/*.glsl)
    list(APPEND depends ${includes})
  endforeach()
  if(EMBED_INTERFACE)
    list(APPEND arguments --interface ${EMBED_INTERFACE})
    list(APPEND outputs ${out}/shader_interface.h)
    list(APPEND depends ${EMBED_INTERFACE})
  endif()
  set(stage_paths "")
  foreach(stage ${EMBED_STAGES})
    get_filename_component(path ${stage} ABSOLUTE)
    list(APPEND stage_paths ${path})
    get_filename_component(file ${stage} NAME)
    list(APPEND outputs ${out}/expanded/${file})
    if(BUILD_TESTING)
      string(REGEX MATCH "\\.(vert|frag|geom|comp)\\.glsl$" kind ${file})
      set(kind ${CMAKE_MATCH_1})
      file(READ ${path} text)
      string(FIND "${text}" "wedge_term.glsl" includes_wedge_term)
      string(FIND "${text}" "PLANAR_CLIP_UNIFORM_LIGHT" planar_clip)
      if(NOT includes_wedge_term EQUAL -1)
        set(variants wedge_term)
      elseif(NOT planar_clip EQUAL -1)
        set(variants planar_clip)
      else()
        set(variants OFF)
      endif()
      wedge_add_test(Glslang.${file} USES glslang
        COMMAND ${CMAKE_COMMAND} -DVALIDATOR=${WEDGE_GLSLANG_VALIDATOR} -DSTAGE=${kind}
                -DFILE=${out}/expanded/${file} -DVARIANTS=${variants}
                -P ${WEDGE_VALIDATE_STAGE_SCRIPT})
    endif()
  endforeach()
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${Python3_EXECUTABLE} ${WEDGE_EMBED_SHADERS_SCRIPT} ${arguments} ${stage_paths}
    DEPENDS ${depends} ${stage_paths}
    COMMENT "Embedding GLSL shaders (${EMBED_NAME})")
  add_library(${target} STATIC ${out}/${EMBED_NAME}.cpp)
  target_include_directories(${target} PUBLIC ${out} ${PROJECT_SOURCE_DIR})
endfunction()
