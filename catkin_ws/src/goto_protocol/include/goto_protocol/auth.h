#pragma once
/// Vehicle authentication on the GoTo link (goto_protocol/README.md section 5): keys, their files,
/// challenges and HELLO proofs. One fleet key (32 random bytes) lives with the scheduler; each
/// vehicle's key is derived from it, HMAC-SHA256(fleet key, vehicle id), so a real robot can be
/// given its own key only and a stolen robot key does not open the other vehicles' sessions.
/// The cryptography is OpenSSL's libcrypto; it stays inside the .cpp.
#include <array>
#include <cstddef>
#include <string>

namespace goto_protocol
{
/// A fleet key or a vehicle key: 32 bytes. All zero means "not set" (no key file ever holds it).
using GotoKey = std::array<unsigned char, 32>;

/// Random bytes of a CHALLENGE nonce (sent as twice as many hex digits).
constexpr std::size_t kGotoNonceBytes = 16;

/// A vehicle's key: HMAC-SHA256(fleet_key, vehicle id as ASCII).
GotoKey deriveVehicleKey(const GotoKey& fleet_key, const std::string& vehicle);

/// A fresh nonce from OpenSSL's CSPRNG, as 2 * kGotoNonceBytes lower-case hex digits.
/// @throws std::runtime_error if the generator fails (never reuse or invent a nonce then)
std::string makeGotoNonce();

/// What a HELLO's proof authenticates: the text `GOTO2 HELLO nonce=<n> vehicle=<v> session=<s>
/// last_seq=<l>`, the values exactly as on the wire (session and last_seq empty when absent). It
/// binds the proof to this connection's nonce (no replay), to the vehicle (no lending), and to the
/// resume request (an eavesdropper cannot turn it into another one).
std::string helloProofText(const std::string& nonce, const std::string& vehicle, const std::string& session,
                           const std::string& last_seq);
/// The proof of a HELLO: HMAC-SHA256(vehicle_key, helloProofText(...)), 64 lower-case hex digits.
std::string helloProof(const GotoKey& vehicle_key, const std::string& nonce, const std::string& vehicle,
                       const std::string& session, const std::string& last_seq);
/// Whether proof (hex, either case) equals expected (hex), compared in constant time so that the
/// time of a refusal tells an attacker nothing about how much of a guess was right.
bool proofMatches(const std::string& expected, const std::string& proof);

/// Lower-case hex of bytes.
std::string toHex(const unsigned char* bytes, std::size_t size);
/// Exactly `digits` hex digits (either case), no sign or prefix.
bool isHexDigits(const std::string& text, std::size_t digits);
/// The key of 64 hex digits; false if text is not that, or is all zero.
bool parseKeyHex(const std::string& text, GotoKey& key);
/// Hex of a key, for writing a key file.
std::string keyHex(const GotoKey& key);
/// The key is not set (all zero).
bool isZeroKey(const GotoKey& key);

/// Reads a key file: 64 hex digits (32 bytes), optionally surrounded by white space (a newline).
/// @throws std::runtime_error naming the file: missing, unreadable, or not one such key
GotoKey loadKeyFile(const std::string& path);
/// loadKeyFile for a node's parameter check: "" with key read, else "<parameter>: <why>".
std::string loadKeyParameter(const std::string& parameter, const std::string& path, GotoKey& key);

/// A vehicle's key from its files: its own key file (key_file), or the fleet key file and its id.
/// Exactly one of the two may be given; a real robot should get key_file only.
/// @throws std::invalid_argument naming the parameters if neither or both are given
/// @throws std::runtime_error from loadKeyFile
GotoKey loadVehicleKey(const std::string& key_file, const std::string& fleet_key_file, const std::string& vehicle);

}  // namespace goto_protocol
