# Which find_package(zerotwo ...) requests the installed version file
# accepts (scripts/check_install.sh passes -DZT_VERSION=M.m.p): the same
# major version, not newer than installed; ranges (CMake >= 3.19) whose
# minimum has our major version and which contain ours.
cmake_minimum_required(VERSION 3.19)
project(zerotwo_versions NONE)

string(REGEX MATCHALL "[0-9]+" _v "${ZT_VERSION}")
list(GET _v 0 M)
list(GET _v 1 m)
math(EXPR M1 "${M} + 1")
math(EXPR m1 "${m} + 1")
math(EXPR M0 "${M} - 1")

set(failures 0)
function(expect want)
  unset(zerotwo_DIR CACHE)
  find_package(zerotwo ${ARGN} QUIET)
  if(want AND NOT zerotwo_FOUND)
    message(SEND_ERROR "find_package(zerotwo ${ARGN}) failed; zerotwo ${ZT_VERSION} satisfies it")
  elseif(NOT want AND zerotwo_FOUND)
    message(SEND_ERROR "find_package(zerotwo ${ARGN}) found zerotwo ${zerotwo_VERSION}")
  else()
    message(STATUS "find_package(zerotwo ${ARGN}): found ${zerotwo_FOUND}, as it should")
  endif()
endfunction()

expect(TRUE)
expect(TRUE ${M}.0)
expect(TRUE ${M}.${m})
expect(TRUE ${ZT_VERSION} EXACT)
expect(FALSE ${M}.${m1})
expect(FALSE ${M1}.0)
expect(FALSE ${M0}.9)
expect(FALSE ${M}.${m1} EXACT)
expect(TRUE ${M}.0...${M1}.0)
expect(TRUE ${M}.0...<${M1})
expect(FALSE ${M}.0...<${M}.${m})
expect(FALSE ${M0}.0...${M1}.0)
