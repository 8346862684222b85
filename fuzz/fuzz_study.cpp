// libFuzzer target: the study parser and validator (load_document + study_from_document) on
// arbitrary bytes. Any exception other than InputError, any crash, hang or unbounded allocation
// is a bug. Build: clang, -DFRACSPH_BUILD_FUZZ=ON; run: fuzz_study -max_total_time=30 CORPUS.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "campaign/document.hpp"
#include "campaign/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = "/tmp/fracsph_fuzz_study_" + std::to_string(::getpid());
  // The first byte picks the format: even YAML, odd JSON.
  const bool json = size > 0 && (data[0] & 1);
  const std::string path = base + (json ? ".json" : ".yaml");
  const std::string text(reinterpret_cast<const char*>(data) + (size ? 1 : 0), size ? size - 1 : 0);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
  }
  try {
    const auto doc = fracsph::campaign::load_document(path);
    (void)fracsph::campaign::study_from_document(doc, text, {});
  } catch (const fracsph::campaign::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
