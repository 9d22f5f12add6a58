-- drive a square: four sides of 500 mm, turning left at each corner
for side = 1, 4 do
  robot.move(500)
  wait(4)
  robot.delta_heading(90)
  wait(2)
end
print("square done")
