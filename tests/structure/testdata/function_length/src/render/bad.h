// Planted for the function-length test: a member function defined in its class, 85 lines,
// whose raw string holds an unbalanced brace and a ')"' that does not end it.
#pragma once

#include <string>

namespace planted {

class Shader {
 public:
  std::string source() const {
    std::string text = R"glsl(
void main() {
  gl_Position = vec4(0.0); )" still inside the string
)glsl";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    text += "// }";
    return text;
  }
};

}  // namespace planted
