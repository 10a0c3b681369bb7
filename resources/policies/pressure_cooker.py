# Adaptive pressure-cooker opening: turn the lid by its handle until it stops locking, then
# lift it. The turning direction is learned from the first turns' feedback.
MAX_ACTIONS = 60


def grasp_lid():
    for attempt in range(1, 4):
        if grasp_part():
            return True, attempt
        log(f"grasp attempt {attempt} on the lid handle failed")
    return False, 3


grasped, actions = grasp_lid()
clockwise = False  # cooker lids usually open counter-clockwise; the feedback corrects it
rotations = 0
failures = 0
lifted = False
while grasped and not lifted and actions < MAX_ACTIONS:
    turned = rotate_part(clockwise=clockwise)
    actions += 1
    if turned:
        rotations += 1
        failures = 0
    else:
        failures += 1
        if rotations == 0 and failures == 1:
            clockwise = not clockwise
            log(f"the lid does not turn; trying clockwise={clockwise}")
    # Try lifting with a probability that grows with the turns; always once it stops.
    stopped = not turned and rotations > 0
    if stopped or random() < min(1.0, 0.15 * rotations):
        actions += 1
        if pull_part():
            log(f"the lid lifts after {rotations} turns")
            for _ in range(3):
                pull_part()
                actions += 1
            lifted = True
    if not lifted and failures >= 3:
        log("the lid handle seems lost; grasping again")
        release_part()
        grasped, used = grasp_lid()
        actions += 1 + used
        failures = 0

log(f"done: lifted={lifted}, rotations={rotations}, actions={actions}")
