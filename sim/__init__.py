"""SAPIEN simulation of the table, the Panda and the handover."""
