add_executable(rcvsim_render_tests render_tests.cpp marker_test.cpp model_file_test.cpp png_file_test.cpp
                                   render_passes_test.cpp
                                   link_render_test.cpp)
target_link_libraries(rcvsim_render_tests PRIVATE rcvsim_render rcvsim_world rcvsim_warnings
                                                  GTest::gtest_main)
# the tests project points with the renderer's own camera (src/render/view.h)
target_include_directories(rcvsim_render_tests PRIVATE ${RCVSIM_SOURCE_DIR}/src/render)
target_compile_definitions(rcvsim_render_tests PRIVATE RCVSIM_SOURCE_DIR="${RCVSIM_SOURCE_DIR}"
  RCVSIM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# The windowed run needs an X server: where xvfb-run exists (tools/setup installs it) the window
# test runs inside a virtual one instead of skipping, so no test is left "not run".
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  gtest_discover_tests(rcvsim_render_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-WindowContext.*")
  add_test(NAME render_window_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
                   $<TARGET_FILE:rcvsim_render_tests> --gtest_filter=WindowContext.*)
  set_tests_properties(render_window_xvfb PROPERTIES TIMEOUT 120)
else()
  gtest_discover_tests(rcvsim_render_tests DISCOVERY_TIMEOUT 60)
endif()

# the video link needs no GL context; the renderer's library brings psnr
add_executable(rcvsim_video_link_tests video_link_test.cpp)
target_link_libraries(rcvsim_video_link_tests PRIVATE rcvsim_video_link rcvsim_render
                                                      rcvsim_warnings GTest::gtest_main)
gtest_discover_tests(rcvsim_video_link_tests DISCOVERY_TIMEOUT 60)
