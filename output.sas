begin_version
3
end_version
begin_metric
1
end_metric
5
begin_variable
var0
-1
12
Atom at(p0)
Atom at(p1)
Atom at(p10)
Atom at(p11)
Atom at(p2)
Atom at(p3)
Atom at(p4)
Atom at(p5)
Atom at(p6)
Atom at(p7)
Atom at(p8)
Atom at(p9)
end_variable
begin_variable
var3
-1
2
Atom observed(p4)
NegatedAtom observed(p4)
end_variable
begin_variable
var2
-1
2
Atom observed(p8)
NegatedAtom observed(p8)
end_variable
begin_variable
var1
-1
2
Atom observed(p9)
NegatedAtom observed(p9)
end_variable
begin_variable
var4
-1
2
Atom covered(p8)
NegatedAtom covered(p8)
end_variable
3
begin_mutex_group
fw
2
1 0
4 1
end_mutex_group
begin_mutex_group
fw
2
2 0
4 1
end_mutex_group
begin_mutex_group
fw
2
3 0
4 1
end_mutex_group
begin_state
0
1
1
1
1
end_state
begin_goal
1
4 0
end_goal
37
begin_operator
goto p0 p1
0
1
0 0 0 1
30
end_operator
begin_operator
goto p0 p4
0
1
0 0 0 6
30
end_operator
begin_operator
goto p1 p0
0
1
0 0 1 0
30
end_operator
begin_operator
goto p1 p2
0
1
0 0 1 4
30
end_operator
begin_operator
goto p1 p5
0
1
0 0 1 7
30
end_operator
begin_operator
goto p10 p11
0
1
0 0 2 3
30
end_operator
begin_operator
goto p10 p6
0
1
0 0 2 8
30
end_operator
begin_operator
goto p10 p9
0
1
0 0 2 11
30
end_operator
begin_operator
goto p11 p10
0
1
0 0 3 2
30
end_operator
begin_operator
goto p11 p7
0
1
0 0 3 9
30
end_operator
begin_operator
goto p2 p1
0
1
0 0 4 1
30
end_operator
begin_operator
goto p2 p3
0
1
0 0 4 5
30
end_operator
begin_operator
goto p2 p6
0
1
0 0 4 8
30
end_operator
begin_operator
goto p3 p2
0
1
0 0 5 4
30
end_operator
begin_operator
goto p3 p7
0
1
0 0 5 9
30
end_operator
begin_operator
goto p4 p0
0
1
0 0 6 0
30
end_operator
begin_operator
goto p4 p5
0
1
0 0 6 7
30
end_operator
begin_operator
goto p4 p8
0
1
0 0 6 10
30
end_operator
begin_operator
goto p5 p1
0
1
0 0 7 1
30
end_operator
begin_operator
goto p5 p4
0
1
0 0 7 6
30
end_operator
begin_operator
goto p5 p6
0
1
0 0 7 8
30
end_operator
begin_operator
goto p5 p9
0
1
0 0 7 11
30
end_operator
begin_operator
goto p6 p10
0
1
0 0 8 2
30
end_operator
begin_operator
goto p6 p2
0
1
0 0 8 4
30
end_operator
begin_operator
goto p6 p5
0
1
0 0 8 7
30
end_operator
begin_operator
goto p6 p7
0
1
0 0 8 9
30
end_operator
begin_operator
goto p7 p11
0
1
0 0 9 3
30
end_operator
begin_operator
goto p7 p3
0
1
0 0 9 5
30
end_operator
begin_operator
goto p7 p6
0
1
0 0 9 8
30
end_operator
begin_operator
goto p8 p4
0
1
0 0 10 6
30
end_operator
begin_operator
goto p8 p9
0
1
0 0 10 11
30
end_operator
begin_operator
goto p9 p10
0
1
0 0 11 2
30
end_operator
begin_operator
goto p9 p5
0
1
0 0 11 7
30
end_operator
begin_operator
goto p9 p8
0
1
0 0 11 10
30
end_operator
begin_operator
observe p4
1
0 6
2
0 4 -1 0
0 1 1 0
36
end_operator
begin_operator
observe p8
1
0 10
2
0 4 -1 0
0 2 1 0
36
end_operator
begin_operator
observe p9
1
0 11
2
0 4 -1 0
0 3 1 0
36
end_operator
0
