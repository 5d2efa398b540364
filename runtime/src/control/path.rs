//! Desired joint paths θd(t) with exact θ̇d, θ̈d, from a scenario's `[path]`.
