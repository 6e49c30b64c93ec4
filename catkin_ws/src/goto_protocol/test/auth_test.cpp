#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "goto_protocol/auth.h"

namespace goto_protocol
{
namespace
{
/// The fleet key 00 01 02 ... 1f: the example of goto_protocol/README.md.
GotoKey exampleFleetKey()
{
  GotoKey key{};
  for (std::size_t i = 0; i < key.size(); ++i)
    key[i] = static_cast<unsigned char>(i);
  return key;
}

std::string tempPath(const std::string& name)
{
  return ::testing::TempDir() + "goto_auth_test_" + std::to_string(::getpid()) + "_" + name;
}

std::string writeFile(const std::string& name, const std::string& content)
{
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

/// The what() of the exception loadKeyFile(path) throws, "" if none.
std::string loadError(const std::string& path)
{
  try
  {
    loadKeyFile(path);
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

TEST(GotoAuthTest, DerivationAndProofMatchTheDocumentedExample)
{
  // The numbers of goto_protocol/README.md section 5, computed there with `openssl dgst`.
  const GotoKey agv_1 = deriveVehicleKey(exampleFleetKey(), "agv_1");
  EXPECT_EQ(keyHex(agv_1), "7087757cddb675a7513f47b4a04aa227286b36475208d22f1aa0267950aac494");
  const std::string nonce = "00112233445566778899aabbccddeeff";
  EXPECT_EQ(helloProofText(nonce, "agv_1", "", ""),
            "GOTO2 HELLO nonce=00112233445566778899aabbccddeeff vehicle=agv_1 session= last_seq=");
  EXPECT_EQ(helloProof(agv_1, nonce, "agv_1", "", ""),
            "bc5e059b09831cc4c05fd95046b1ee8e25b15a2cc0270d6d6e2523fd4b1b1b58");
  EXPECT_EQ(helloProof(agv_1, nonce, "agv_1", "3f9a61c2-1", "3"),
            "86a5243a7c630b371664ba095516d2076388c98b57ff03e875d596a7f38d410d");
  EXPECT_NE(keyHex(deriveVehicleKey(exampleFleetKey(), "agv_2")), keyHex(agv_1));
}

TEST(GotoAuthTest, ProofsCompareByValue)
{
  const std::string proof =
    helloProof(deriveVehicleKey(exampleFleetKey(), "agv_1"), std::string(32, 'a'), "agv_1", "", "");
  EXPECT_TRUE(proofMatches(proof, proof));
  std::string upper = proof;
  for (char& c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  EXPECT_TRUE(proofMatches(proof, upper));
  std::string flipped = proof;
  flipped.back() = flipped.back() == '0' ? '1' : '0';
  EXPECT_FALSE(proofMatches(proof, flipped));
  EXPECT_FALSE(proofMatches(proof, proof.substr(0, 63)));
  EXPECT_FALSE(proofMatches(proof, ""));
  EXPECT_FALSE(proofMatches(proof, std::string(64, 'g')));
}

TEST(GotoAuthTest, NoncesAreFreshHex)
{
  const std::string a = makeGotoNonce();
  const std::string b = makeGotoNonce();
  EXPECT_TRUE(isHexDigits(a, 2 * kGotoNonceBytes)) << a;
  EXPECT_NE(a, b);
}

TEST(GotoAuthTest, KeyFilesAreReadWithOrWithoutNewline)
{
  const std::string hex = keyHex(exampleFleetKey());
  EXPECT_EQ(keyHex(loadKeyFile(writeFile("newline.key", hex + "\n"))), hex);
  EXPECT_EQ(keyHex(loadKeyFile(writeFile("bare.key", hex))), hex);
  EXPECT_EQ(keyHex(loadKeyFile(writeFile("spaced.key", "  " + hex + " \r\n\n"))), hex);
  std::string upper = hex;
  for (char& c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  EXPECT_EQ(keyHex(loadKeyFile(writeFile("upper.key", upper + "\n"))), hex);
}

TEST(GotoAuthTest, KeyFileErrorsNameTheFile)
{
  const std::string missing = tempPath("missing.key");
  std::remove(missing.c_str());
  std::string error = loadError(missing);
  EXPECT_NE(error.find("'" + missing + "'"), std::string::npos) << error;
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;

  const std::string hex = keyHex(exampleFleetKey());
  for (const auto& [name, content] : std::vector<std::pair<std::string, std::string>>{
         {"empty.key", ""},
         {"short.key", hex.substr(0, 62) + "\n"},
         {"long.key", hex + "00\n"},
         {"nothex.key", hex.substr(0, 63) + "g\n"},
         {"two.key", hex + "\n" + hex + "\n"},
         {"zero.key", std::string(64, '0') + "\n"},
         {"huge.key", std::string(100000, 'a')},
       })
  {
    const std::string path = writeFile(name, content);
    error = loadError(path);
    EXPECT_NE(error.find("'" + path + "'"), std::string::npos) << name << ": " << error;
    EXPECT_NE(error.find("not a key"), std::string::npos) << name << ": " << error;
    EXPECT_EQ(error.find(hex.substr(0, 16)), std::string::npos) << "never echo a key: " << error;
  }
  const std::string directory = ::testing::TempDir();
  EXPECT_FALSE(loadError(directory).empty()) << "a directory is no key file";
  EXPECT_THROW(loadKeyFile(""), std::runtime_error);
}

TEST(GotoAuthTest, AKeyParameterIsReadOrNamedWithItsFile)
{
  GotoKey key{};
  EXPECT_EQ(loadKeyParameter("fleet_key_file", writeFile("param.key", keyHex(exampleFleetKey()) + "\n"), key), "");
  EXPECT_EQ(key, exampleFleetKey());
  const std::string missing = tempPath("param_missing.key");
  std::remove(missing.c_str());
  const std::string error = loadKeyParameter("fleet_key_file", missing, key);
  EXPECT_EQ(error.rfind("fleet_key_file: ", 0), 0u) << error;
  EXPECT_NE(error.find("'" + missing + "'"), std::string::npos) << error;
}

TEST(GotoAuthTest, AVehicleKeyComesFromExactlyOneFile)
{
  const GotoKey fleet = exampleFleetKey();
  const std::string fleet_file = writeFile("fleet.key", keyHex(fleet) + "\n");
  const std::string own_file = writeFile("agv_1.key", keyHex(deriveVehicleKey(fleet, "agv_1")) + "\n");
  EXPECT_EQ(loadVehicleKey("", fleet_file, "agv_1"), deriveVehicleKey(fleet, "agv_1"));
  EXPECT_EQ(loadVehicleKey(own_file, "", "agv_1"), deriveVehicleKey(fleet, "agv_1"));
  EXPECT_THROW(loadVehicleKey("", "", "agv_1"), std::invalid_argument);
  EXPECT_THROW(loadVehicleKey(own_file, fleet_file, "agv_1"), std::invalid_argument);
  EXPECT_THROW(loadVehicleKey(tempPath("missing.key"), "", "agv_1"), std::runtime_error);
}

}  // namespace
}  // namespace goto_protocol
