# Naive lamp policy: always treat the switch as a push button, whatever the feedback says.
touch_part()
push_part()
release_part()
