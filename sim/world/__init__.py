"""The simulated world: static geometry, the world-file format and geometric queries."""
