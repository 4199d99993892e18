trees:
	Main: always_success
