# Provides scenes/assets/sky.exr: Blender's measured "courtyard" HDR when the set-up script
# extracted blender-data, else an analytic sky from `bendrt envmap sky`.
# Called with -DHDR=... -DOUT=... -DBENDRT=...
if(EXISTS "${HDR}")
  file(COPY_FILE "${HDR}" "${OUT}" ONLY_IF_DIFFERENT)
else()
  message(STATUS "blender-data HDR not found: generating an analytic sky")
  execute_process(COMMAND "${BENDRT}" envmap sky -o "${OUT}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bendrt envmap sky failed")
  endif()
endif()
