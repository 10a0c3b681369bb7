# Adaptive portafilter removal: turn the handle until the bayonet releases, then take the
# portafilter out, down, by pulling or by sliding it, whichever the feedback shows to work.
MAX_ACTIONS = 60


def grasp_handle():
    for attempt in range(1, 4):
        if grasp_part():
            return True, attempt
        log(f"grasp attempt {attempt} on the portafilter handle failed")
    return False, 3


def take_out():
    # Push down along the approach (the handle is held from above), else pull, else slide it
    # either way along the fingers; returns (moved, actions used).
    for way in range(4):
        if try_way(way):
            for _ in range(3):
                try_way(way)
            return True, way + 4
    return False, 4


def try_way(way):
    if way == 0:
        return push_part()
    if way == 1:
        return pull_part()
    return move_part(positive=(way == 2))


grasped, actions = grasp_handle()
clockwise = False
rotations = 0
failures = 0
removed = False
while grasped and not removed and actions < MAX_ACTIONS:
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
    stopped = not turned and rotations > 0
    if stopped or random() < min(1.0, 0.15 * rotations):
        removed, used = take_out()
        actions += used
        if removed:
            log(f"the portafilter comes out after {rotations} turns")
    if not removed and failures >= 3:
        log("the handle seems lost; grasping again")
        release_part()
        grasped, used = grasp_handle()
        actions += 1 + used
        failures = 0

log(f"done: removed={removed}, rotations={rotations}, actions={actions}")
