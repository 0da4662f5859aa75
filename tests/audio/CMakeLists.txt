# audio tests: everything renders through the OpenAL loopback device, so no sound card is needed
add_executable(rcvsim_audio_tests audio_engine_test.cpp wav_test.cpp)
target_link_libraries(rcvsim_audio_tests PRIVATE rcvsim_audio rcvsim_wav GTest::gtest_main
                      rcvsim_warnings)
target_compile_definitions(rcvsim_audio_tests PRIVATE
  RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RCVSIM_SOUNDGEN="$<TARGET_FILE:rcvsim-soundgen>")
add_dependencies(rcvsim_audio_tests rcvsim-soundgen)
gtest_discover_tests(rcvsim_audio_tests DISCOVERY_TIMEOUT 60)
