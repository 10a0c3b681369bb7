# Adaptive microwave opening: try the door first; if it is locked, press the release button
# and try again. The door opens by pulling or by swinging, whichever the feedback shows.


def open_door(steps):
    # Keeps the motion that moves; switches after a miss; stops after three misses in a row.
    way = 0  # 0: pull, 1: move positive, 2: move negative
    moved = 0
    misses = 0
    while moved < steps and misses < 3:
        if way == 0:
            ok = pull_part()
        else:
            ok = move_part(positive=(way == 1))
        if ok:
            moved += 1
            misses = 0
        else:
            misses += 1
            way = (way + 1) % 3
    return moved


def try_door():
    if not (grasp_part("the door handle") or grasp_part("the door handle")):
        log("could not grasp the door handle")
        return 0
    moved = open_door(8)
    if moved == 0:
        release_part()
    return moved


def press_button():
    for attempt in range(1, 3):
        if touch_part("the button"):
            pressed = push_part()
            release_part()
            return pressed
        log(f"touch attempt {attempt} on the button failed")
    return False


moved = try_door()
if moved == 0:
    log("the door does not move: it may be locked; pressing the button")
    if press_button():
        log("the button gives")
    else:
        log("the button did not move; trying the door anyway")
    moved = try_door()
log(f"done: the door moved {moved} steps")
