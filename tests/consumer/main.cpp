#include <cstdio>

#include <repose/doe/coding.h>

int main() {
  const repose::doe::Factor a{"A", 0.2, 0.6};
  const double coded = repose::doe::encode(a, 0.5);
  std::printf("coded %.3f\n", coded);
  return coded > 0.4999 && coded < 0.5001 ? 0 : 1;
}
