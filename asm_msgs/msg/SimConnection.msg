# A connection the simulator made between two installed components (part of SimState).
string a                     # component id (the smaller index)
string b
