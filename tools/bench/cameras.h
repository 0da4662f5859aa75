// rcvsim-bench cameras: frame time of the HUD against the number and size of camera views.
#pragma once

namespace rcvsim::bench {

/// Runs the paper's camera matrix (Fig. 4); flags in cameras.cpp's usage text.
int runCamerasBench(int argc, char** argv);

}  // namespace rcvsim::bench
