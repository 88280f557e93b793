// CiA 402 statusword decoding, controlword commands and the power state
// machine's transitions (numbers as in the CiA 402 state diagram).
#include <gtest/gtest.h>

#include "drivers/canopen/cia402.hpp"

using namespace dvlc::drivers::cia402;

TEST(Cia402, DecodesStatuswords) {
  EXPECT_EQ(decode_statusword(0x0000), State::NotReadyToSwitchOn);
  EXPECT_EQ(decode_statusword(0x0250), State::SwitchOnDisabled);
  EXPECT_EQ(decode_statusword(0x0231), State::ReadyToSwitchOn);
  EXPECT_EQ(decode_statusword(0x0233), State::SwitchedOn);
  EXPECT_EQ(decode_statusword(0x0637), State::OperationEnabled);
  EXPECT_EQ(decode_statusword(0x0617), State::QuickStopActive);
  EXPECT_EQ(decode_statusword(0x021F), State::FaultReactionActive);
  EXPECT_EQ(decode_statusword(0x0218), State::Fault);
  for (auto s : {State::NotReadyToSwitchOn, State::SwitchOnDisabled, State::ReadyToSwitchOn, State::SwitchedOn,
                 State::OperationEnabled, State::QuickStopActive, State::FaultReactionActive, State::Fault})
    EXPECT_EQ(decode_statusword(encode_statusword(s) | kSwRemote | kSwTargetReached), s) << to_string(s);
}

TEST(Cia402, DecodesControlwords) {
  EXPECT_EQ(decode_controlword(0x0006, false), Command::Shutdown);
  EXPECT_EQ(decode_controlword(0x0007, false), Command::SwitchOn);
  EXPECT_EQ(decode_controlword(0x000F, false), Command::EnableOperation);
  EXPECT_EQ(decode_controlword(0x001F, false), Command::EnableOperation);  // + new setpoint
  EXPECT_EQ(decode_controlword(0x0002, false), Command::QuickStop);
  EXPECT_EQ(decode_controlword(0x000B, false), Command::QuickStop);
  EXPECT_EQ(decode_controlword(0x0000, false), Command::DisableVoltage);
  EXPECT_EQ(decode_controlword(0x0080, true), Command::FaultReset);
  EXPECT_EQ(decode_controlword(0x0080, false), Command::None);  // held high: no edge
}

TEST(Cia402, PowerUpSequenceReachesOperationEnabled) {
  State s = State::SwitchOnDisabled;
  s = next_state(s, Command::Shutdown);  // 2
  EXPECT_EQ(s, State::ReadyToSwitchOn);
  s = next_state(s, Command::SwitchOn);  // 3
  EXPECT_EQ(s, State::SwitchedOn);
  s = next_state(s, Command::EnableOperation);  // 4
  EXPECT_EQ(s, State::OperationEnabled);
  // Enable straight from switch-on-disabled is not a transition.
  EXPECT_EQ(next_state(State::SwitchOnDisabled, Command::EnableOperation), State::SwitchOnDisabled);
}

TEST(Cia402, QuickStopFaultAndDisable) {
  EXPECT_EQ(next_state(State::OperationEnabled, Command::QuickStop), State::QuickStopActive);    // 11
  EXPECT_EQ(next_state(State::QuickStopActive, Command::EnableOperation), State::OperationEnabled);  // 16
  EXPECT_EQ(next_state(State::QuickStopActive, Command::DisableVoltage), State::SwitchOnDisabled);   // 12
  EXPECT_EQ(next_state(State::OperationEnabled, Command::DisableOperation), State::SwitchedOn);  // 5
  EXPECT_EQ(next_state(State::OperationEnabled, Command::Shutdown), State::ReadyToSwitchOn);     // 8
  EXPECT_EQ(next_state(State::OperationEnabled, Command::DisableVoltage), State::SwitchOnDisabled);  // 9
  EXPECT_EQ(next_state(State::SwitchedOn, Command::QuickStop), State::SwitchOnDisabled);         // 10
  EXPECT_EQ(next_state(State::ReadyToSwitchOn, Command::QuickStop), State::SwitchOnDisabled);    // 7
  EXPECT_EQ(next_state(State::Fault, Command::FaultReset), State::SwitchOnDisabled);             // 15
  EXPECT_EQ(next_state(State::Fault, Command::Shutdown), State::Fault);
  EXPECT_EQ(next_state(State::Fault, Command::EnableOperation), State::Fault);
}

TEST(Cia402, MasterStepsTowardEnabled) {
  EXPECT_EQ(controlword_toward_enabled(State::Fault), kCwFaultReset);
  EXPECT_EQ(controlword_toward_enabled(State::SwitchOnDisabled), kCwShutdown);
  EXPECT_EQ(controlword_toward_enabled(State::ReadyToSwitchOn), kCwSwitchOn);
  EXPECT_EQ(controlword_toward_enabled(State::SwitchedOn), kCwEnableOperation);
  EXPECT_EQ(controlword_toward_enabled(State::QuickStopActive), kCwEnableOperation);
  // Walking the device with the master's words ends enabled from any state.
  for (State start : {State::Fault, State::SwitchOnDisabled, State::ReadyToSwitchOn, State::QuickStopActive}) {
    State s = start;
    uint16_t prev = 0;
    for (int i = 0; i < 6 && s != State::OperationEnabled; ++i) {
      const uint16_t cw = controlword_toward_enabled(s);
      s = next_state(s, decode_controlword(cw, (cw & 0x80) && !(prev & 0x80)));
      prev = cw;
    }
    EXPECT_EQ(s, State::OperationEnabled) << to_string(start);
  }
}
