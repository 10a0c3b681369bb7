# Adaptive lamp switching: the switch may be a push button, or a knob that turns one way or
# the other. Press it first; if it does not give, grasp it and turn it each way in turn.


def press(tries):
    # A push button: reach it with the gripper closed and push one step.
    for attempt in range(1, tries + 1):
        if touch_part():
            pressed = push_part()
            release_part()
            if pressed:
                return True
            log("the switch does not give when pushed")
            return False
        log(f"touch attempt {attempt} failed")
    return False


def turn(clockwise):
    # A rotary switch: grasp it and turn until it stops; True when it turned at all.
    if not (grasp_part() or grasp_part()):
        log("could not grasp the switch")
        return False
    turns = 0
    while turns < 3 and rotate_part(clockwise=clockwise):
        turns += 1
    release_part()
    log(f"turning clockwise={clockwise}: {turns} steps")
    return turns > 0


switched = press(2)
if switched:
    log("the switch is a push button: pressed")
else:
    first = random() < 0.5  # no reason to prefer a direction
    switched = turn(first)
    if not switched:
        switched = turn(not first)
log(f"done: switched={switched}")
