local n = 0
while true do
  n = n + 1
  print("tick", n)
  wait(1)
end
