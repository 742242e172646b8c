"""Who carries a decision out besides text only: the SAPIEN simulation as a robot."""
