// A Fast DDS XML profile named in a config must be the one the participant runs with: Fast DDS
// itself ignores the default profile of a file loaded at run time, which once left every test on
// builtin multicast transports while its config said loopback or shared memory.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <filesystem>
#include <fstream>

#include "momentum/transport/dds_node.hpp"

namespace momentum::transport {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("momentum_profile_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string participantProfile(const std::string& name, bool is_default, int participant_id) {
  return "<participant profile_name=\"" + name + "\"" + (is_default ? " is_default_profile=\"true\"" : "") +
         "><rtps><participantID>" + std::to_string(participant_id) +
         "</participantID><useBuiltinTransports>false</useBuiltinTransports>"
         "<userTransports><transport_id>udp_" +
         name + "</transport_id></userTransports></rtps></participant>";
}

std::string transport(const std::string& name) {
  return "<transport_descriptor><transport_id>udp_" + name +
         "</transport_id><type>UDPv4</type><interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>"
         "</transport_descriptor>";
}

std::string profileFile(const std::string& transports, const std::string& participants) {
  return "<?xml version=\"1.0\"?><dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>"
         "<transport_descriptors>" +
         transports + "</transport_descriptors>" + participants + "</profiles></dds>";
}

TEST(FastDdsProfile, TheFilesDefaultParticipantProfileIsApplied) {
  const std::string file =
      writeFile("default.xml", profileFile(transport("a") + transport("b"),
                                           participantProfile("a", false, 5) + participantProfile("b", true, 7)));
  for (int twice = 0; twice < 2; ++twice) {  // the file is loaded once per process, used each time
    DdsNode node(151, file);
    const auto qos = node.participant()->get_qos();
    EXPECT_EQ(qos.wire_protocol().participant_id, 7);
    EXPECT_FALSE(qos.transport().use_builtin_transports);
  }
}

TEST(FastDdsProfile, TheOnlyParticipantProfileIsAppliedWithoutTheDefaultMark) {
  const std::string file = writeFile("single.xml", profileFile(transport("c"), participantProfile("c", false, 6)));
  DdsNode node(152, file);
  EXPECT_EQ(node.participant()->get_qos().wire_protocol().participant_id, 6);
}

TEST(FastDdsProfile, AnAmbiguousMissingOrMalformedFileIsAnErrorNamingIt) {
  const std::string ambiguous =
      writeFile("ambiguous.xml", profileFile(transport("d") + transport("e"),
                                             participantProfile("d", false, 1) + participantProfile("e", false, 2)));
  const std::string malformed = writeFile("malformed.xml", "<dds><profiles><participant");
  for (const std::string& file : {ambiguous, malformed, std::string("/nonexistent/profile.xml")}) {
    try {
      DdsNode node(153, file);
      ADD_FAILURE() << "accepted " << file;
    } catch (const TransportError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace momentum::transport
