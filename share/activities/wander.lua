-- Wander: drive ahead, and turn away from whatever the front sonars hear within 700 mm.
-- Sonars 3 and 4 look ahead (10 degrees either side), 1 and 2 to the front left, 5 and 6
-- to the front right.
local function nearest(...)
  local best = math.huge
  for _, i in ipairs({...}) do
    local r = robot.sonar(i)
    if r and r < best then best = r end
  end
  return best
end

while true do
  local ahead = nearest(3, 4)
  local left, right = nearest(1, 2), nearest(5, 6)
  if ahead < 700 then
    robot.velocity(0)
    robot.turn(left < right and -40 or 40)   -- away from the nearer side
  else
    robot.velocity(250)
    robot.turn(0)
  end
  wait(0.2)
end
