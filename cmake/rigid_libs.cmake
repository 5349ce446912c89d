# Run with cmake -P by CMakeLists.txt after cargo: makes the libraries that
# are installed from cargo's staticlib, so that both export rigid_* alone.
#   0. objcopy: the embedded LLVM bitcode dropped;
#   1. ld -r: one relocatable object of the rigid_* exports and what they
#      reach (--gc-sections drops the rest of std);
#   2. objcopy: every other defined symbol made local (the compiler runtime's
#      __muldc3, __divdc3, … can no longer replace the application's);
#   3. librigid.a holds that object; librigid.so.<version> is linked from it
#      with the version script (node RIGID_<major>.<minor>) and -z defs.
# Inputs: IN (cargo's librigid.a), OUT (directory), MAP, SONAME, REAL, and the
# tools LD, OBJCOPY, NM, AR, CC.
foreach(v IN ITEMS IN OUT MAP SONAME REAL LD OBJCOPY NM AR CC)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "rigid_libs.cmake: ${v} is not set")
  endif()
endforeach()
set(work "${OUT}/objects")
file(MAKE_DIRECTORY "${work}")

# The embedded LLVM bitcode (an LTO build's is a whole module) off first:
# binutils' LTO plugin would take the objects for its own IR and list none.
execute_process(COMMAND "${OBJCOPY}" --remove-section=.llvmbc --remove-section=.llvmcmd "${IN}" "${work}/input.a"
                COMMAND_ERROR_IS_FATAL ANY)
set(IN "${work}/input.a")
execute_process(COMMAND "${NM}" -g --defined-only "${IN}"
                OUTPUT_VARIABLE listing ERROR_QUIET COMMAND_ERROR_IS_FATAL ANY)
string(REGEX MATCHALL "[ \t][TDRB] rigid_[A-Za-z0-9_]+" hits "${listing}")
set(exports)
foreach(h IN LISTS hits)
  string(REGEX REPLACE "^.* " "" name "${h}")
  list(APPEND exports "${name}")
endforeach()
list(REMOVE_DUPLICATES exports)
list(SORT exports)
list(LENGTH exports count)
if(count EQUAL 0)
  message(FATAL_ERROR "rigid_libs.cmake: no rigid_* export in ${IN}")
endif()
list(JOIN exports "\n" text)
file(WRITE "${work}/exports.txt" "${text}\n")
set(undef)
foreach(name IN LISTS exports)
  list(APPEND undef -u "${name}")
endforeach()

execute_process(COMMAND "${LD}" -r --gc-sections ${undef} -o "${work}/rigid_all.o" "${IN}"
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${OBJCOPY}" "--keep-global-symbols=${work}/exports.txt"
                        "${work}/rigid_all.o" "${work}/rigid.o"
                COMMAND_ERROR_IS_FATAL ANY)
file(REMOVE "${OUT}/librigid.a")
execute_process(COMMAND "${AR}" rcsD "${OUT}/librigid.a" "${work}/rigid.o" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${CC}" -shared -o "${OUT}/${REAL}" "${work}/rigid.o"
                        "-Wl,-soname,${SONAME}" "-Wl,--version-script=${MAP}" -Wl,--gc-sections
                        -Wl,-z,defs -Wl,-z,relro,-z,now -Wl,--as-needed
                        -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc
                COMMAND_ERROR_IS_FATAL ANY)
file(CREATE_LINK "${REAL}" "${OUT}/${SONAME}" SYMBOLIC)
file(CREATE_LINK "${SONAME}" "${OUT}/librigid.so" SYMBOLIC)
