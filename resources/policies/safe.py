# Adaptive safe opening. Try the handle first: turning the knob of an unlocked safe locks it.
# Only if the door will not move, turn the knob (either way) to its end, then try again.


def open_door(steps):
    # Keeps the motion that moves; switches after a miss; stops after three misses in a row.
    way = 0  # 0: pull, 1: move positive, 2: move negative
    moved = 0
    misses = 0
    while moved < steps and misses < 3:
        ok = pull_part() if way == 0 else move_part(positive=(way == 1))
        if ok:
            moved += 1
            misses = 0
        else:
            misses += 1
            way = (way + 1) % 3
    return moved


def grasp(part):
    if grasp_part(part) or grasp_part(part):
        return True
    log(f"could not grasp {part}")
    return False


def try_handle():
    if not grasp("the handle"):
        return 0
    moved = open_door(8)
    if moved == 0:
        release_part()
    return moved


def turn_knob():
    # Turns until the knob stops at the end of its travel; returns the steps turned. A failed turn
    # may be a slipped grip: grasp afresh before the other way, and once before taking a stop.
    if not grasp("the knob"):
        return 0
    clockwise = random() < 0.5
    turns = 0
    switched = regrasped = False
    while turns < 12:
        if rotate_part(clockwise=clockwise):
            turns += 1
            regrasped = False
            continue
        if turns == 0 and not switched:
            clockwise, switched = not clockwise, True
            log(f"the knob does not turn; trying clockwise={clockwise}")
        elif not regrasped:
            regrasped = True
            log(f"the knob stopped after {turns} steps; grasping it again")
        else:
            break
        release_part()
        if not grasp("the knob"):
            return turns
    release_part()
    return turns


moved = try_handle()
if moved == 0:
    log("the door is locked; turning the knob")
    log(f"the knob turned {turn_knob()} steps")
    moved = try_handle()
log(f"done: the door moved {moved} steps")
