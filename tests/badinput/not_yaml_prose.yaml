This is not a scenario file.
It is a sentence about a vehicle.
