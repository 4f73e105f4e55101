#include "map_image.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tmprl/world/diagnostics.hpp"
#include "tmprl/world/png_file.hpp"

namespace tmprl::world {
namespace {

// Netpbm header token, skipping whitespace and # comments.
bool pnmToken(std::istream& in, std::string& tok) {
  tok.clear();
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (!std::isspace(c)) break;
  }
  if (c == EOF) return false;
  tok.push_back(static_cast<char>(c));
  while ((c = in.peek()) != EOF && !std::isspace(c) && c != '#') tok.push_back(static_cast<char>(in.get()));
  return true;
}

// Reads P2 (ASCII) or P5 (binary, 8 or 16 bit) greymaps. Returns an empty image and sets
// `why` on failure.
GrayImage readPgm(const std::filesystem::path& file, std::string& why) {
  std::string bytes;
  if (std::string err = readInputFile(file, "image '" + file.string() + "'", bytes); !err.empty()) {
    why = err;
    return {};
  }
  std::istringstream in(bytes);
  std::string magic, tw, th, tm;
  if (!pnmToken(in, magic) || (magic != "P5" && magic != "P2") || !pnmToken(in, tw) || !pnmToken(in, th) ||
      !pnmToken(in, tm)) {
    why = "image '" + file.string() + "' is not a PGM (expected a P2 or P5 header)";
    return {};
  }
  // Whole tokens only: "16255ey" is not a height.
  auto number = [](const std::string& t, long& v) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos) return false;
    v = std::stol(t);
    return true;
  };
  long w = 0, h = 0, maxval = 0;
  if (!number(tw, w) || !number(th, h) || !number(tm, maxval)) {
    why = "image '" + file.string() + "' has a malformed PGM header";
    return {};
  }
  const long kMaxSide = 1 << 15;
  if (w <= 0 || h <= 0 || w > kMaxSide || h > kMaxSide || maxval <= 0 || maxval > 65535) {
    why = "image '" + file.string() + "' has a PGM header out of range (" + tw + " x " + th + ", maxval " +
          tm + ")";
    return {};
  }
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  // The pixels must be there before anything is allocated for them: a header can claim a
  // billion pixels in a file of twenty bytes (found by fuzzing).
  const std::size_t rest =
      bytes.size() - std::min<std::size_t>(bytes.size(), static_cast<std::size_t>(in.tellg()));
  const int bytes_per_pixel = maxval < 256 ? 1 : 2;
  const std::size_t least =
      magic == "P5" ? n * bytes_per_pixel + 1 : 2 * n - 1;  // P2: a digit and a space each
  if (rest < least) {
    why = "image '" + file.string() + "' is truncated: its header says " + tw + " x " + th +
          " pixels, but only " + std::to_string(rest) + " bytes follow it";
    return {};
  }
  GrayImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.value.resize(n);
  const double scale = 255.0 / static_cast<double>(maxval);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    const int bytes = bytes_per_pixel;
    std::vector<unsigned char> raw(n * bytes);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size()) {
      why = "image '" + file.string() + "' is truncated: " + std::to_string(in.gcount()) + " of " +
            std::to_string(raw.size()) + " bytes of pixels";
      return {};
    }
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned v = bytes == 1 ? raw[i] : (static_cast<unsigned>(raw[2 * i]) << 8) | raw[2 * i + 1];
      img.value[i] = std::min(255.0, v * scale);
    }
  } else {
    std::string tok;
    for (std::size_t i = 0; i < n; ++i) {
      if (!pnmToken(in, tok)) {
        why = "image '" + file.string() + "' is truncated: " + std::to_string(i) + " of " +
              std::to_string(n) + " pixels";
        return {};
      }
      char* end = nullptr;
      const long v = std::strtol(tok.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > maxval) {
        why = "image '" + file.string() + "' has a bad pixel value '" + tok + "'";
        return {};
      }
      img.value[i] = std::min(255.0, v * scale);
    }
  }
  return img;
}

}  // namespace

GrayImage readMapImage(const std::filesystem::path& file, std::string& why) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png") return readPgm(file, why);
  std::string unused;
  if (std::string err = readInputFile(file, "image '" + file.string() + "'", unused); !err.empty()) {
    why = err;
    return {};
  }
  try {
    const RgbaPixels rgba = readPngFile(file.string());
    GrayImage img;
    img.width = rgba.width;
    img.height = rgba.height;
    img.value.resize(static_cast<std::size_t>(img.width) * img.height);
    // map_server averages the colour channels and ignores alpha in trinary mode.
    for (std::size_t i = 0; i < img.value.size(); ++i) {
      const std::uint8_t* c = &rgba.rgba[4 * i];
      img.value[i] = (c[0] + c[1] + c[2]) / 3.0;
    }
    return img;
  } catch (const std::exception& e) {
    why = e.what();
    return {};
  }
}

}  // namespace tmprl::world
