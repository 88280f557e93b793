#include "drivers/canopen/cia402.hpp"

namespace dvlc::drivers::cia402 {

const char* to_string(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn: return "not-ready-to-switch-on";
    case State::SwitchOnDisabled: return "switch-on-disabled";
    case State::ReadyToSwitchOn: return "ready-to-switch-on";
    case State::SwitchedOn: return "switched-on";
    case State::OperationEnabled: return "operation-enabled";
    case State::QuickStopActive: return "quick-stop-active";
    case State::FaultReactionActive: return "fault-reaction-active";
    case State::Fault: return "fault";
  }
  return "?";
}

const char* to_string(Command c) {
  switch (c) {
    case Command::None: return "none";
    case Command::Shutdown: return "shutdown";
    case Command::SwitchOn: return "switch-on";
    case Command::EnableOperation: return "enable-operation";
    case Command::DisableVoltage: return "disable-voltage";
    case Command::QuickStop: return "quick-stop";
    case Command::DisableOperation: return "disable-operation";
    case Command::FaultReset: return "fault-reset";
  }
  return "?";
}

State decode_statusword(uint16_t sw) {
  if ((sw & 0x004F) == 0x0000) return State::NotReadyToSwitchOn;
  if ((sw & 0x004F) == 0x0040) return State::SwitchOnDisabled;
  if ((sw & 0x006F) == 0x0021) return State::ReadyToSwitchOn;
  if ((sw & 0x006F) == 0x0023) return State::SwitchedOn;
  if ((sw & 0x006F) == 0x0027) return State::OperationEnabled;
  if ((sw & 0x006F) == 0x0007) return State::QuickStopActive;
  if ((sw & 0x004F) == 0x000F) return State::FaultReactionActive;
  if ((sw & 0x004F) == 0x0008) return State::Fault;
  return State::NotReadyToSwitchOn;  // unlisted pattern
}

uint16_t encode_statusword(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn: return 0x0000;
    case State::SwitchOnDisabled: return 0x0040;
    case State::ReadyToSwitchOn: return 0x0021;
    case State::SwitchedOn: return 0x0033;
    case State::OperationEnabled: return 0x0037;
    case State::QuickStopActive: return 0x0017;
    case State::FaultReactionActive: return 0x001F;
    case State::Fault: return 0x0008;
  }
  return 0;
}

Command decode_controlword(uint16_t cw, bool fault_reset_edge) {
  if (fault_reset_edge) return Command::FaultReset;
  if (cw & 0x0080) return Command::None;  // reset held high: no other command
  if ((cw & 0x0002) == 0) return Command::DisableVoltage;           // xxxx xx0x
  if ((cw & 0x0006) == 0x0002) return Command::QuickStop;           // xxxx x01x
  if ((cw & 0x0007) == 0x0006) return Command::Shutdown;            // xxxx x110
  if ((cw & 0x000F) == 0x0007) return Command::SwitchOn;            // xxxx 0111 (also disable operation)
  if ((cw & 0x000F) == 0x000F) return Command::EnableOperation;     // xxxx 1111
  return Command::None;
}

State next_state(State s, Command c) {
  using S = State;
  using C = Command;
  switch (s) {
    case S::NotReadyToSwitchOn:
    case S::FaultReactionActive:
      return s;  // left by the device on its own
    case S::Fault:
      return c == C::FaultReset ? S::SwitchOnDisabled : s;                   // 15
    case S::SwitchOnDisabled:
      return c == C::Shutdown ? S::ReadyToSwitchOn : s;                      // 2
    case S::ReadyToSwitchOn:
      if (c == C::SwitchOn) return S::SwitchedOn;                            // 3
      if (c == C::DisableVoltage || c == C::QuickStop) return S::SwitchOnDisabled;  // 7
      return s;
    case S::SwitchedOn:
      if (c == C::EnableOperation) return S::OperationEnabled;               // 4
      if (c == C::Shutdown) return S::ReadyToSwitchOn;                       // 6
      if (c == C::DisableVoltage || c == C::QuickStop) return S::SwitchOnDisabled;  // 10
      return s;
    case S::OperationEnabled:
      if (c == C::SwitchOn || c == C::DisableOperation) return S::SwitchedOn;  // 5
      if (c == C::Shutdown) return S::ReadyToSwitchOn;                       // 8
      if (c == C::QuickStop) return S::QuickStopActive;                      // 11
      if (c == C::DisableVoltage) return S::SwitchOnDisabled;                // 9
      return s;
    case S::QuickStopActive:
      if (c == C::EnableOperation) return S::OperationEnabled;               // 16
      if (c == C::DisableVoltage) return S::SwitchOnDisabled;                // 12
      return s;
  }
  return s;
}

uint16_t controlword_toward_enabled(State s) {
  switch (s) {
    case State::Fault: return kCwFaultReset;
    case State::SwitchOnDisabled: return kCwShutdown;
    case State::ReadyToSwitchOn: return kCwSwitchOn;
    case State::SwitchedOn:
    case State::OperationEnabled:
    case State::QuickStopActive: return kCwEnableOperation;
    case State::NotReadyToSwitchOn:
    case State::FaultReactionActive: return kCwDisableVoltage;
  }
  return kCwDisableVoltage;
}

}  // namespace dvlc::drivers::cia402
