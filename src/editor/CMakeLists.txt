# the scenario editor's model: a scenario file's text and every edit to it, written as a person
# would and read back by the scenario loader; no window (the app draws it)
add_library(rcvsim_editor STATIC editor_model.cpp toml_text.cpp)
target_link_libraries(rcvsim_editor PUBLIC rcvsim_scenario PRIVATE PkgConfig::TOMLPP rcvsim_warnings)
