#include "goto_protocol/auth.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace goto_protocol
{
namespace
{
/// A key file is one line; anything much longer is not a key file (and is not read whole).
constexpr std::size_t kMaxKeyFileBytes = 256;

GotoKey hmacSha256(const GotoKey& key, const std::string& text)
{
  GotoKey mac{};
  unsigned int size = 0;
  const unsigned char* done = HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()),
                                   reinterpret_cast<const unsigned char*>(text.data()), text.size(), mac.data(), &size);
  if (done == nullptr || size != mac.size())
    throw std::runtime_error("HMAC-SHA256 failed in OpenSSL");
  return mac;
}

int hexValue(char c)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

/// Decodes text of exactly 2 * size hex digits into bytes; false if it is not that.
bool fromHex(const std::string& text, unsigned char* bytes, std::size_t size)
{
  if (!isHexDigits(text, 2 * size))
    return false;
  for (std::size_t i = 0; i < size; ++i)
    bytes[i] = static_cast<unsigned char>(hexValue(text[2 * i]) * 16 + hexValue(text[2 * i + 1]));
  return true;
}

std::string trimmed(const std::string& text)
{
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin])) != 0)
    ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1])) != 0)
    --end;
  return text.substr(begin, end - begin);
}

}  // namespace

GotoKey deriveVehicleKey(const GotoKey& fleet_key, const std::string& vehicle)
{
  return hmacSha256(fleet_key, vehicle);
}

std::string makeGotoNonce()
{
  unsigned char bytes[kGotoNonceBytes];
  if (RAND_bytes(bytes, static_cast<int>(sizeof bytes)) != 1)
    throw std::runtime_error("OpenSSL's RAND_bytes failed: no nonce");
  return toHex(bytes, sizeof bytes);
}

std::string helloProofText(const std::string& nonce, const std::string& vehicle, const std::string& session,
                           const std::string& last_seq)
{
  return "GOTO2 HELLO nonce=" + nonce + " vehicle=" + vehicle + " session=" + session + " last_seq=" + last_seq;
}

std::string helloProof(const GotoKey& vehicle_key, const std::string& nonce, const std::string& vehicle,
                       const std::string& session, const std::string& last_seq)
{
  const GotoKey mac = hmacSha256(vehicle_key, helloProofText(nonce, vehicle, session, last_seq));
  return toHex(mac.data(), mac.size());
}

bool proofMatches(const std::string& expected, const std::string& proof)
{
  GotoKey want{};
  GotoKey got{};
  // The lengths are public (a proof has one length), so only the bytes need a constant-time compare.
  if (!fromHex(expected, want.data(), want.size()) || !fromHex(proof, got.data(), got.size()))
    return false;
  return CRYPTO_memcmp(want.data(), got.data(), want.size()) == 0;
}

std::string toHex(const unsigned char* bytes, std::size_t size)
{
  static const char* digits = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * size);
  for (std::size_t i = 0; i < size; ++i)
  {
    hex += digits[bytes[i] >> 4];
    hex += digits[bytes[i] & 0x0f];
  }
  return hex;
}

bool isHexDigits(const std::string& text, std::size_t digits)
{
  if (text.size() != digits)
    return false;
  for (char c : text)
    if (hexValue(c) < 0)
      return false;
  return true;
}

bool parseKeyHex(const std::string& text, GotoKey& key)
{
  GotoKey parsed{};
  if (!fromHex(text, parsed.data(), parsed.size()) || isZeroKey(parsed))
    return false;
  key = parsed;
  return true;
}

std::string keyHex(const GotoKey& key)
{
  return toHex(key.data(), key.size());
}

bool isZeroKey(const GotoKey& key)
{
  unsigned char any = 0;
  for (unsigned char byte : key)
    any |= byte;
  return any == 0;
}

GotoKey loadKeyFile(const std::string& path)
{
  const std::string what = "key file '" + path + "'";
  if (path.empty())
    throw std::runtime_error("key file: no path given");
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw std::runtime_error(what + ": cannot open: " + std::strerror(errno));
  std::string text(kMaxKeyFileBytes + 1, '\0');
  file.read(&text[0], static_cast<std::streamsize>(text.size()));
  if (file.bad())
    throw std::runtime_error(what + ": cannot read: " + std::strerror(errno));
  text.resize(static_cast<std::size_t>(file.gcount()));
  GotoKey key{};
  // The content is never echoed: a malformed file may still hold most of a secret.
  if (text.size() > kMaxKeyFileBytes || !parseKeyHex(trimmed(text), key))
    throw std::runtime_error(what +
                             ": not a key (expected 64 hex digits, 32 bytes, not all zero; create one with "
                             "`rosrun goto_protocol goto_key new <file>`)");
  return key;
}

std::string loadKeyParameter(const std::string& parameter, const std::string& path, GotoKey& key)
{
  try
  {
    key = loadKeyFile(path);
  }
  catch (const std::exception& e)
  {
    return parameter + ": " + e.what();
  }
  return "";
}

GotoKey loadVehicleKey(const std::string& key_file, const std::string& fleet_key_file, const std::string& vehicle)
{
  if (key_file.empty() == fleet_key_file.empty())
    throw std::invalid_argument(key_file.empty()
                                  ? "key_file, fleet_key_file: one is required (the vehicle's key, or the fleet key)"
                                  : "key_file, fleet_key_file: give only one (the vehicle's key, or the fleet key)");
  if (!key_file.empty())
    return loadKeyFile(key_file);
  return deriveVehicleKey(loadKeyFile(fleet_key_file), vehicle);
}

}  // namespace goto_protocol
