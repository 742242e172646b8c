"""Who carries a decision out: the robot protocol, text only, and the SAPIEN simulation."""
