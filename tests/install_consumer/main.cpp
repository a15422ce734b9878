// Links against the installed library and evaluates the kernel (eq. 13) once.
#include <wcmps/kernel.hpp>
#include <cstdio>

int main() {
  const double w = wcmps::kernelWeight(0.5, 1.0);  // (1 - 0.5)^3
  std::printf("W(0.5, 1) = %g\n", w);
  return w == 0.125 ? 0 : 1;
}
