# The generated pusher-slider functions in a plain C program (CMake build).
#
#   cmake -S examples/embed_c -B build/embed_c && cmake --build build/embed_c
#   ./build/embed_c/embed_demo
#
# In your own project, copy the three files of generated/ (pscg.h, pscg_model.h,
# pscg_model.c) and add the `pscg_model` library below.
cmake_minimum_required(VERSION 3.10)
project(pscg_embed_c C)

set(PSCG_GENERATED "${CMAKE_CURRENT_SOURCE_DIR}/../../generated" CACHE PATH "folder of pscg.h and pscg_model.c")
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Werror)
endif()

# The model functions: one C file, the C standard library and libm.
add_library(pscg_model STATIC "${PSCG_GENERATED}/pscg_model.c")
target_include_directories(pscg_model PUBLIC "${PSCG_GENERATED}")
find_library(PSCG_LIBM m)
if(PSCG_LIBM)
  target_link_libraries(pscg_model PUBLIC ${PSCG_LIBM})
endif()

add_executable(embed_demo embed_demo.c)
target_link_libraries(embed_demo PRIVATE pscg_model)

find_package(Threads)
if(Threads_FOUND)
  add_executable(embed_threads embed_threads.c)
  target_link_libraries(embed_threads PRIVATE pscg_model Threads::Threads)
endif()
