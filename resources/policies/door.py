# Adaptive door opening: turn the lever handle (either way) until the latch frees, then pull
# or swing the door open with whichever motion the feedback shows to work.
MAX_ACTIONS = 60


def grasp_handle():
    for attempt in range(1, 4):
        if grasp_part():
            return True, attempt
        log(f"grasp attempt {attempt} on the door handle failed")
    return False, 3


def open_door(steps):
    # Keeps the motion that moves; switches after a miss; stops after three misses in a row.
    way = 0  # 0: pull, 1: move positive, 2: move negative
    moved = 0
    misses = 0
    used = 0
    while moved < steps and misses < 3:
        if way == 0:
            ok = pull_part()
        else:
            ok = move_part(positive=(way == 1))
        used += 1
        if ok:
            moved += 1
            misses = 0
        else:
            misses += 1
            way = (way + 1) % 3
    return moved, used


grasped, actions = grasp_handle()
clockwise = random() < 0.5
rotations = 0
failures = 0
opened = 0
while grasped and opened == 0 and actions < MAX_ACTIONS:
    turned = rotate_part(clockwise=clockwise)
    actions += 1
    if turned:
        rotations += 1
        failures = 0
    else:
        failures += 1
        if rotations == 0 and failures == 1:
            clockwise = not clockwise
            log(f"the handle does not turn; trying clockwise={clockwise}")
    if (not turned and rotations > 0) or random() < min(1.0, 0.3 * rotations):
        opened, used = open_door(1)
        actions += used
        if opened:
            # The latch stays free: turned back, the handle leaves the wrist roll for the swing.
            back = 0
            while back < rotations and rotate_part(clockwise=not clockwise):
                back += 1
            more, used = open_door(8)
            opened += more
            actions += back + used
        log(f"after {rotations} turns the door moved {opened} steps")
    if opened == 0 and failures >= 3:
        log("the handle seems lost; grasping again")
        release_part()
        grasped, used = grasp_handle()
        actions += 1 + used
        failures = 0

log(f"done: opened steps={opened}, rotations={rotations}, actions={actions}")
