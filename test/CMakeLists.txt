cmake_minimum_required(VERSION 3.0.2)
project(asm_test)
find_package(catkin REQUIRED)
catkin_package()
