#include "gl_util.h"

#include <cstddef>

namespace rcvsim::render {

void bindVertexLayout(GLuint vao, GLuint vbo, GLuint ibo) {
  glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
  glVertexArrayElementBuffer(vao, ibo);
  const struct {
    GLuint index;
    GLint size;
    GLenum type;
    GLboolean normalized;
    size_t offset;
  } attributes[] = {{0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position)},
                    {1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal)},
                    {2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, rgba)},
                    {3, 1, GL_FLOAT, GL_FALSE, offsetof(Vertex, belt)}};
  for (const auto& a : attributes) {
    glEnableVertexArrayAttrib(vao, a.index);
    glVertexArrayAttribFormat(vao, a.index, a.size, a.type, a.normalized, GLuint(a.offset));
    glVertexArrayAttribBinding(vao, a.index, 0);
  }
}

namespace {

Result<GLuint> compile(const std::string& name, GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char log[2048] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  glDeleteShader(shader);
  return Error{"", 0, 0, name,
               std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                   " shader does not compile: " + log};
}

}  // namespace

Result<GLuint> buildProgram(const std::string& name, const char* vertex, const char* fragment) {
  auto vs = compile(name, GL_VERTEX_SHADER, vertex);
  if (!vs) return vs.errors();
  auto fs = compile(name, GL_FRAGMENT_SHADER, fragment);
  if (!fs) {
    glDeleteShader(vs.value());
    return fs.errors();
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs.value());
  glAttachShader(program, fs.value());
  glLinkProgram(program);
  glDeleteShader(vs.value());
  glDeleteShader(fs.value());
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return program;
  char log[2048] = {};
  glGetProgramInfoLog(program, sizeof log, nullptr, log);
  glDeleteProgram(program);
  return Error{"", 0, 0, name, std::string("program does not link: ") + log};
}

}  // namespace rcvsim::render
