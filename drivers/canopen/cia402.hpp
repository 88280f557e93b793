#pragma once
// Pure CiA 402 (drives and motion control) definitions: the object indices
// used here, the controlword commands, the statusword decoding, and the
// device-side transition table of the power state machine.
#include <cstdint>

namespace dvlc::drivers::cia402 {

// Object dictionary indices.
constexpr uint16_t kControlword = 0x6040;
constexpr uint16_t kStatusword = 0x6041;
constexpr uint16_t kModesOfOperation = 0x6060;
constexpr uint16_t kModesOfOperationDisplay = 0x6061;
constexpr uint16_t kPositionActual = 0x6064;
constexpr uint16_t kVelocityActual = 0x606C;
constexpr uint16_t kTargetPosition = 0x607A;
constexpr uint16_t kProfileVelocity = 0x6081;
constexpr uint16_t kProfileAcceleration = 0x6083;
constexpr uint16_t kProfileDeceleration = 0x6084;
constexpr uint16_t kQuickStopDeceleration = 0x6085;
constexpr uint16_t kTargetVelocity = 0x60FF;
constexpr uint16_t kDigitalOutputs = 0x60FE;  // sub 1: physical outputs
constexpr uint16_t kErrorCode = 0x603F;

enum class Mode : int8_t { ProfilePosition = 1, ProfileVelocity = 3 };

// Controlword commands (bits 0..3 and 7).
constexpr uint16_t kCwShutdown = 0x0006;
constexpr uint16_t kCwSwitchOn = 0x0007;
constexpr uint16_t kCwEnableOperation = 0x000F;
constexpr uint16_t kCwDisableVoltage = 0x0000;
constexpr uint16_t kCwQuickStop = 0x0002;
constexpr uint16_t kCwDisableOperation = 0x0007;
constexpr uint16_t kCwFaultReset = 0x0080;
// Operation-mode-specific bits.
constexpr uint16_t kCwNewSetpoint = 0x0010;          // bit 4, profile position
constexpr uint16_t kCwChangeSetImmediately = 0x0020; // bit 5
constexpr uint16_t kCwRelative = 0x0040;             // bit 6
constexpr uint16_t kCwHalt = 0x0100;                 // bit 8

// Statusword bits.
constexpr uint16_t kSwReadyToSwitchOn = 0x0001;
constexpr uint16_t kSwSwitchedOn = 0x0002;
constexpr uint16_t kSwOperationEnabled = 0x0004;
constexpr uint16_t kSwFault = 0x0008;
constexpr uint16_t kSwVoltageEnabled = 0x0010;
constexpr uint16_t kSwQuickStop = 0x0020;            // 0 = quick stop active
constexpr uint16_t kSwSwitchOnDisabled = 0x0040;
constexpr uint16_t kSwWarning = 0x0080;
constexpr uint16_t kSwRemote = 0x0200;
constexpr uint16_t kSwTargetReached = 0x0400;
constexpr uint16_t kSwSetpointAcknowledge = 0x1000;  // bit 12, profile position
constexpr uint16_t kSwFollowingError = 0x2000;

enum class State {
  NotReadyToSwitchOn,
  SwitchOnDisabled,
  ReadyToSwitchOn,
  SwitchedOn,
  OperationEnabled,
  QuickStopActive,
  FaultReactionActive,
  Fault,
};

const char* to_string(State s);

// The state a statusword reports (CiA 402 table of statusword patterns).
State decode_statusword(uint16_t sw);
// The state bits of a statusword for a state (bits 0..3, 5, 6; plus voltage).
uint16_t encode_statusword(State s);

// A controlword's device-control command, decoded.
enum class Command { None, Shutdown, SwitchOn, EnableOperation, DisableVoltage, QuickStop, DisableOperation, FaultReset };
const char* to_string(Command c);
// fault_reset_edge: bit 7 rose since the previous controlword.
Command decode_controlword(uint16_t cw, bool fault_reset_edge);

// Device side: the state after applying a command (internal transitions
// such as NotReadyToSwitchOn -> SwitchOnDisabled are the device's business).
State next_state(State current, Command cmd);

// Master side: the controlword that moves a drive from `current` one step
// toward OperationEnabled (fault reset from Fault, shutdown from
// SwitchOnDisabled, ...). Mode-specific bits are the caller's to add.
uint16_t controlword_toward_enabled(State current);

}  // namespace dvlc::drivers::cia402
