# cmake -DSPV=in.spv -DOUT=out.cpp -DIDENT=name -P EmbedSpirv.cmake
# Writes the SPIR-V words of SPV as a uint32_t array (little-endian host).
file(READ ${SPV} hex HEX)
string(LENGTH "${hex}" len)
math(EXPR rem "${len} % 8")
if(NOT rem EQUAL 0 OR len EQUAL 0)
  message(FATAL_ERROR "${SPV}: not a SPIR-V binary (size not a multiple of 4)")
endif()
# Reorder each 4-byte group to a little-endian 0x word literal.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
string(REGEX REPLACE "((0x........u,){8})" "\\1\n" words "${words}")
math(EXPR count "${len} / 8")
file(WRITE ${OUT}.tmp "// Generated from ${SPV}\n#include <cstddef>\n#include <cstdint>\nnamespace vedute::shaders {\nextern const uint32_t ${IDENT}[] = {\n${words}\n};\nextern const size_t ${IDENT}_words = ${count};\n}\n")
file(RENAME ${OUT}.tmp ${OUT})
