# GUI tests under Xvfb (label gui).
