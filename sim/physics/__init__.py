"""Robot physics: kinematics, the P3AT body with collisions, bumpers and odometry."""
