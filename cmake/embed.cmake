# Writes the file INPUT as a C++ raw string literal to OUTPUT, for a source to #include:
#   cmake -DINPUT=page.html -DOUTPUT=page.inc -P embed.cmake
file(READ ${INPUT} content)
string(FIND "${content}" ")aip_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the literal's delimiter )aip_embed\"")
endif()
file(WRITE ${OUTPUT}.tmp "R\"aip_embed(${content})aip_embed\"\n")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
