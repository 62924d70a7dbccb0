#include "wasm/gl_program.hpp"

#include <GLES3/gl3.h>

#include "wasm/gl_shaders.hpp"

namespace ink {

namespace {

std::string completed(const char* source) {
  std::string s = source;
  if (s.rfind("#version", 0) == 0) return s;
  return std::string("#version 300 es\nprecision highp float;\n") + glsl::kColourSpace + s;
}

unsigned compile(GLenum type, const char* source, std::string& error) {
  const std::string text = completed(source);
  const char* p = text.c_str();
  unsigned shader = glCreateShader(type);
  glShaderSource(shader, 1, &p, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string("shader: ") + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

unsigned makeProgram(const char* vertex, const char* fragment, std::string& error) {
  unsigned vs = compile(GL_VERTEX_SHADER, vertex, error);
  unsigned fs = vs ? compile(GL_FRAGMENT_SHADER, fragment, error) : 0;
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    return 0;
  }
  unsigned program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[1024] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error = std::string("shader program failed to link: ") + log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

void setSceneToClip(int location, const ClipTransform& clip) {
  const float m[6] = {clip.matrix[0], clip.matrix[1], clip.matrix[2], clip.matrix[3], clip.offset[0], clip.offset[1]};
  glUniformMatrix3x2fv(location, 1, GL_FALSE, m);
}

}  // namespace ink
