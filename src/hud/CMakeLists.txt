# HUD logic without graphics: layout, camera cycling, overlay quads and text; and the training
# layer's screens and panels, which fill Dear ImGui's draw lists (render draws them).
add_library(rcvsim_hud STATIC hud.cpp hud_instruments.cpp hud_panels.cpp training_text.cpp
                              training_ui.cpp review_ui.cpp instructor_ui.cpp ui_screens.cpp
                              launcher_ui.cpp editor_ui.cpp)
target_link_libraries(rcvsim_hud PUBLIC rcvsim_core PRIVATE rcvsim_stb rcvsim_warnings
                                                            PkgConfig::IMGUI)
