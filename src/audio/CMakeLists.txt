# WAV reading and writing without OpenAL: the sound generator and the headless recorder use it
add_library(rcvsim_wav STATIC wav.cpp)
target_link_libraries(rcvsim_wav PUBLIC rcvsim_core PRIVATE rcvsim_warnings)

# the only module that talks to OpenAL (openal-soft: ALC_SOFT_loopback for offline rendering)
pkg_check_modules(OPENAL REQUIRED IMPORTED_TARGET openal)
add_library(rcvsim_audio STATIC audio_engine.cpp)
target_link_libraries(rcvsim_audio PUBLIC rcvsim_core rcvsim_wav PRIVATE PkgConfig::OPENAL
                      rcvsim_warnings)
