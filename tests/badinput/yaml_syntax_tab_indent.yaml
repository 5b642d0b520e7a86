name: bad
duration: 10
trajectory:
	type: setpoint
