//! What the robot knows of an object: its kinematic parameters only (being written).
