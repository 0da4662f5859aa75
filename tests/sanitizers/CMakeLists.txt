# Support for the sanitizer run (the asan preset; README in this folder says how it fits):
# - rcvsim_keep_gl_driver: a tiny LD_PRELOAD library that keeps Mesa's DRI driver mapped until
#   exit so LeakSanitizer can see the driver's own static pointers (keep_gl_driver.c, lsan.supp);
#   the asan test preset preloads it from this folder of build-asan.
# - planted_use_after_free: a deliberate heap-use-after-free, no part of the suite, built and
#   registered only with -DRCVSIM_PLANT_USE_AFTER_FREE=ON to show the sanitizer run failing:
#     cmake --preset asan -DRCVSIM_PLANT_USE_AFTER_FREE=ON && cmake --build --preset asan &&
#     ctest --preset asan -R planted        # fails with ASan's heap-use-after-free report
#     cmake --preset asan                   # the preset turns it OFF again (.ci/run does too)
option(RCVSIM_PLANT_USE_AFTER_FREE
       "Build and register the planted use-after-free (a test that must fail under ASan)" OFF)

if(RCVSIM_SANITIZE)
  add_library(rcvsim_keep_gl_driver MODULE keep_gl_driver.c)
  # plain C without the sanitizers: it is preloaded into every process ctest starts, xvfb-run,
  # Xvfb and cmake -P included, and it must not bring a second sanitizer runtime into them
  set_target_properties(rcvsim_keep_gl_driver PROPERTIES PREFIX "" COMPILE_OPTIONS "" LINK_OPTIONS ""
                        C_VISIBILITY_PRESET default)
  target_compile_options(rcvsim_keep_gl_driver PRIVATE -Wall -Wextra -Werror)
  target_link_libraries(rcvsim_keep_gl_driver PRIVATE ${CMAKE_DL_LIBS})
endif()

if(RCVSIM_PLANT_USE_AFTER_FREE)
  if(NOT RCVSIM_SANITIZE)
    message(WARNING "rcvsim: RCVSIM_PLANT_USE_AFTER_FREE without RCVSIM_SANITIZE: nothing "
                    "reports the planted bug (use the asan preset)")
  endif()
  add_executable(planted_use_after_free planted_use_after_free.cpp)
  target_link_libraries(planted_use_after_free PRIVATE rcvsim_warnings)
  add_test(NAME planted_use_after_free COMMAND planted_use_after_free)
endif()
