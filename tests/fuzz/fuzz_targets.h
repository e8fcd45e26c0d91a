// libFuzzer entry points for every parser (profile, trajectory, session, protocol JSON; trajectory
// CSV; an OpenSim motion file; a device recording)
// and for the quoting of the scripts `study --emit` writes.
// Each target also checks properties that must hold for any input it accepts: what loads,
// saves and loads again unchanged; a valid trajectory builds and its limits can be checked;
// a valid session simulates without crashing. A violated property aborts (a finding).
//
// The same functions run in the ordinary test suite over tests/fuzz/corpus (replay_main.cpp),
// so every corpus file — including each crash the fuzzer ever found — is a regression test.
#pragma once

#include <cstddef>
#include <cstdint>

namespace kjosim::fuzz {
int profileTarget(const std::uint8_t* data, std::size_t size);
int trajectoryTarget(const std::uint8_t* data, std::size_t size);
int sessionTarget(const std::uint8_t* data, std::size_t size);
int csvTarget(const std::uint8_t* data, std::size_t size);
/// A device recording (engine/identify/recording.h) and, when it reads, its identification.
int recordingTarget(const std::uint8_t* data, std::size_t size);
/// A protocol file (engine/io/protocol_io.h), read beside the bundled protocols: what reads
/// writes and reads back to the same text.
int protocolTarget(const std::uint8_t* data, std::size_t size);
/// An OpenSim motion file (engine/io/motion_io.h): what imports builds as a trajectory.
int motionTarget(const std::uint8_t* data, std::size_t size);
/// The emitted cluster scripts' quoting (fuzz_emit.cpp): runs bash, so slower per input.
int emitTarget(const std::uint8_t* data, std::size_t size);
}  // namespace kjosim::fuzz
