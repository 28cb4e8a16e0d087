# derive_generate(TARGET <target> MODEL <model.toml> [NAMESPACE <name>] [OUTPUT_DIR <dir>] [OPTIONS <derive options>...])
#
# Generates <name>.hpp from a model file at build time and adds its folder to the target's
# include path. The header is regenerated whenever the model file or derive changes.
# NAMESPACE defaults to the model file's stem (furuta_paper.toml -> furuta_paper), which is
# also the header's name. OPTIONS are passed to `derive generate` (e.g. --no-cse).
function(derive_generate)
  cmake_parse_arguments(ARG "" "TARGET;MODEL;NAMESPACE;OUTPUT_DIR" "OPTIONS" ${ARGN})
  if(NOT ARG_TARGET OR NOT ARG_MODEL)
    message(FATAL_ERROR "derive_generate: TARGET and MODEL are required")
  endif()
  get_filename_component(model "${ARG_MODEL}" ABSOLUTE)
  if(NOT ARG_NAMESPACE)
    get_filename_component(ARG_NAMESPACE "${model}" NAME_WE)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/derive_generated/${ARG_TARGET}")
  endif()
  set(header "${ARG_OUTPUT_DIR}/${ARG_NAMESPACE}.hpp")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND derive generate "${model}" -o "${ARG_OUTPUT_DIR}" --namespace ${ARG_NAMESPACE} ${ARG_OPTIONS}
    DEPENDS "${model}" derive
    COMMENT "derive generate ${ARG_NAMESPACE}.hpp"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE "${header}")
  target_include_directories(${ARG_TARGET} PRIVATE "${ARG_OUTPUT_DIR}")
endfunction()
