"""Robot-side server of the AdaRPG robot bridge protocol (docs/robot.md), version 1."""
PROTOCOL_VERSION = 1
