print("unclosed"
wait(1
