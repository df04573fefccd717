/* The shared library libauvplan.so has no sources of its own: it is the static libraries
   auvplan_core and auvplan_geometry linked whole (CMakeLists.txt, "shared library"). CMake needs
   one source file per library target; this empty translation unit is it. */
typedef int auvplan_shared_library_has_no_sources_of_its_own;
