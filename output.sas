begin_version
3
end_version
begin_metric
1
end_metric
150
begin_variable
var0
-1
2
Atom ended()
Atom flying()
end_variable
begin_variable
var1
-1
76
Atom at(p0)
Atom at(p11)
Atom at(p12)
Atom at(p123)
Atom at(p124)
Atom at(p13)
Atom at(p14)
Atom at(p148)
Atom at(p149)
Atom at(p15)
Atom at(p150)
Atom at(p16)
Atom at(p17)
Atom at(p174)
Atom at(p175)
Atom at(p18)
Atom at(p19)
Atom at(p199)
Atom at(p20)
Atom at(p200)
Atom at(p21)
Atom at(p22)
Atom at(p224)
Atom at(p225)
Atom at(p23)
Atom at(p24)
Atom at(p249)
Atom at(p250)
Atom at(p274)
Atom at(p275)
Atom at(p298)
Atom at(p299)
Atom at(p300)
Atom at(p323)
Atom at(p324)
Atom at(p325)
Atom at(p348)
Atom at(p349)
Atom at(p353)
Atom at(p372)
Atom at(p373)
Atom at(p374)
Atom at(p380)
Atom at(p395)
Atom at(p396)
Atom at(p397)
Atom at(p398)
Atom at(p399)
Atom at(p407)
Atom at(p408)
Atom at(p409)
Atom at(p410)
Atom at(p411)
Atom at(p412)
Atom at(p413)
Atom at(p414)
Atom at(p415)
Atom at(p416)
Atom at(p417)
Atom at(p418)
Atom at(p419)
Atom at(p420)
Atom at(p421)
Atom at(p422)
Atom at(p423)
Atom at(p424)
Atom at(p45)
Atom at(p46)
Atom at(p47)
Atom at(p48)
Atom at(p49)
Atom at(p72)
Atom at(p73)
Atom at(p74)
Atom at(p98)
Atom at(p99)
end_variable
begin_variable
var148
-1
2
Atom observed(p11)
NegatedAtom observed(p11)
end_variable
begin_variable
var149
-1
2
Atom done(p11)
NegatedAtom done(p11)
end_variable
begin_variable
var146
-1
2
Atom observed(p12)
NegatedAtom observed(p12)
end_variable
begin_variable
var147
-1
2
Atom done(p12)
NegatedAtom done(p12)
end_variable
begin_variable
var144
-1
2
Atom observed(p123)
NegatedAtom observed(p123)
end_variable
begin_variable
var145
-1
2
Atom done(p123)
NegatedAtom done(p123)
end_variable
begin_variable
var142
-1
2
Atom observed(p124)
NegatedAtom observed(p124)
end_variable
begin_variable
var143
-1
2
Atom done(p124)
NegatedAtom done(p124)
end_variable
begin_variable
var140
-1
2
Atom observed(p13)
NegatedAtom observed(p13)
end_variable
begin_variable
var141
-1
2
Atom done(p13)
NegatedAtom done(p13)
end_variable
begin_variable
var138
-1
2
Atom observed(p14)
NegatedAtom observed(p14)
end_variable
begin_variable
var139
-1
2
Atom done(p14)
NegatedAtom done(p14)
end_variable
begin_variable
var136
-1
2
Atom observed(p148)
NegatedAtom observed(p148)
end_variable
begin_variable
var137
-1
2
Atom done(p148)
NegatedAtom done(p148)
end_variable
begin_variable
var134
-1
2
Atom observed(p149)
NegatedAtom observed(p149)
end_variable
begin_variable
var135
-1
2
Atom done(p149)
NegatedAtom done(p149)
end_variable
begin_variable
var132
-1
2
Atom observed(p15)
NegatedAtom observed(p15)
end_variable
begin_variable
var133
-1
2
Atom done(p15)
NegatedAtom done(p15)
end_variable
begin_variable
var130
-1
2
Atom observed(p150)
NegatedAtom observed(p150)
end_variable
begin_variable
var131
-1
2
Atom done(p150)
NegatedAtom done(p150)
end_variable
begin_variable
var128
-1
2
Atom observed(p16)
NegatedAtom observed(p16)
end_variable
begin_variable
var129
-1
2
Atom done(p16)
NegatedAtom done(p16)
end_variable
begin_variable
var126
-1
2
Atom observed(p17)
NegatedAtom observed(p17)
end_variable
begin_variable
var127
-1
2
Atom done(p17)
NegatedAtom done(p17)
end_variable
begin_variable
var124
-1
2
Atom observed(p174)
NegatedAtom observed(p174)
end_variable
begin_variable
var125
-1
2
Atom done(p174)
NegatedAtom done(p174)
end_variable
begin_variable
var122
-1
2
Atom observed(p175)
NegatedAtom observed(p175)
end_variable
begin_variable
var123
-1
2
Atom done(p175)
NegatedAtom done(p175)
end_variable
begin_variable
var120
-1
2
Atom observed(p18)
NegatedAtom observed(p18)
end_variable
begin_variable
var121
-1
2
Atom done(p18)
NegatedAtom done(p18)
end_variable
begin_variable
var118
-1
2
Atom observed(p19)
NegatedAtom observed(p19)
end_variable
begin_variable
var119
-1
2
Atom done(p19)
NegatedAtom done(p19)
end_variable
begin_variable
var116
-1
2
Atom observed(p199)
NegatedAtom observed(p199)
end_variable
begin_variable
var117
-1
2
Atom done(p199)
NegatedAtom done(p199)
end_variable
begin_variable
var114
-1
2
Atom observed(p20)
NegatedAtom observed(p20)
end_variable
begin_variable
var115
-1
2
Atom done(p20)
NegatedAtom done(p20)
end_variable
begin_variable
var112
-1
2
Atom observed(p200)
NegatedAtom observed(p200)
end_variable
begin_variable
var113
-1
2
Atom done(p200)
NegatedAtom done(p200)
end_variable
begin_variable
var110
-1
2
Atom observed(p21)
NegatedAtom observed(p21)
end_variable
begin_variable
var111
-1
2
Atom done(p21)
NegatedAtom done(p21)
end_variable
begin_variable
var108
-1
2
Atom observed(p22)
NegatedAtom observed(p22)
end_variable
begin_variable
var109
-1
2
Atom done(p22)
NegatedAtom done(p22)
end_variable
begin_variable
var106
-1
2
Atom observed(p224)
NegatedAtom observed(p224)
end_variable
begin_variable
var107
-1
2
Atom done(p224)
NegatedAtom done(p224)
end_variable
begin_variable
var104
-1
2
Atom observed(p225)
NegatedAtom observed(p225)
end_variable
begin_variable
var105
-1
2
Atom done(p225)
NegatedAtom done(p225)
end_variable
begin_variable
var102
-1
2
Atom observed(p23)
NegatedAtom observed(p23)
end_variable
begin_variable
var103
-1
2
Atom done(p23)
NegatedAtom done(p23)
end_variable
begin_variable
var100
-1
2
Atom observed(p24)
NegatedAtom observed(p24)
end_variable
begin_variable
var101
-1
2
Atom done(p24)
NegatedAtom done(p24)
end_variable
begin_variable
var98
-1
2
Atom observed(p249)
NegatedAtom observed(p249)
end_variable
begin_variable
var99
-1
2
Atom done(p249)
NegatedAtom done(p249)
end_variable
begin_variable
var96
-1
2
Atom observed(p250)
NegatedAtom observed(p250)
end_variable
begin_variable
var97
-1
2
Atom done(p250)
NegatedAtom done(p250)
end_variable
begin_variable
var94
-1
2
Atom observed(p274)
NegatedAtom observed(p274)
end_variable
begin_variable
var95
-1
2
Atom done(p274)
NegatedAtom done(p274)
end_variable
begin_variable
var92
-1
2
Atom observed(p275)
NegatedAtom observed(p275)
end_variable
begin_variable
var93
-1
2
Atom done(p275)
NegatedAtom done(p275)
end_variable
begin_variable
var90
-1
2
Atom observed(p298)
NegatedAtom observed(p298)
end_variable
begin_variable
var91
-1
2
Atom done(p298)
NegatedAtom done(p298)
end_variable
begin_variable
var88
-1
2
Atom observed(p299)
NegatedAtom observed(p299)
end_variable
begin_variable
var89
-1
2
Atom done(p299)
NegatedAtom done(p299)
end_variable
begin_variable
var86
-1
2
Atom observed(p300)
NegatedAtom observed(p300)
end_variable
begin_variable
var87
-1
2
Atom done(p300)
NegatedAtom done(p300)
end_variable
begin_variable
var84
-1
2
Atom observed(p323)
NegatedAtom observed(p323)
end_variable
begin_variable
var85
-1
2
Atom done(p323)
NegatedAtom done(p323)
end_variable
begin_variable
var82
-1
2
Atom observed(p324)
NegatedAtom observed(p324)
end_variable
begin_variable
var83
-1
2
Atom done(p324)
NegatedAtom done(p324)
end_variable
begin_variable
var80
-1
2
Atom observed(p325)
NegatedAtom observed(p325)
end_variable
begin_variable
var81
-1
2
Atom done(p325)
NegatedAtom done(p325)
end_variable
begin_variable
var78
-1
2
Atom observed(p348)
NegatedAtom observed(p348)
end_variable
begin_variable
var79
-1
2
Atom done(p348)
NegatedAtom done(p348)
end_variable
begin_variable
var76
-1
2
Atom observed(p349)
NegatedAtom observed(p349)
end_variable
begin_variable
var77
-1
2
Atom done(p349)
NegatedAtom done(p349)
end_variable
begin_variable
var74
-1
2
Atom observed(p372)
NegatedAtom observed(p372)
end_variable
begin_variable
var75
-1
2
Atom done(p372)
NegatedAtom done(p372)
end_variable
begin_variable
var72
-1
2
Atom observed(p373)
NegatedAtom observed(p373)
end_variable
begin_variable
var73
-1
2
Atom done(p373)
NegatedAtom done(p373)
end_variable
begin_variable
var70
-1
2
Atom observed(p374)
NegatedAtom observed(p374)
end_variable
begin_variable
var71
-1
2
Atom done(p374)
NegatedAtom done(p374)
end_variable
begin_variable
var68
-1
2
Atom observed(p380)
NegatedAtom observed(p380)
end_variable
begin_variable
var69
-1
2
Atom done(p380)
NegatedAtom done(p380)
end_variable
begin_variable
var66
-1
2
Atom observed(p395)
NegatedAtom observed(p395)
end_variable
begin_variable
var67
-1
2
Atom done(p395)
NegatedAtom done(p395)
end_variable
begin_variable
var64
-1
2
Atom observed(p396)
NegatedAtom observed(p396)
end_variable
begin_variable
var65
-1
2
Atom done(p396)
NegatedAtom done(p396)
end_variable
begin_variable
var62
-1
2
Atom observed(p397)
NegatedAtom observed(p397)
end_variable
begin_variable
var63
-1
2
Atom done(p397)
NegatedAtom done(p397)
end_variable
begin_variable
var60
-1
2
Atom observed(p398)
NegatedAtom observed(p398)
end_variable
begin_variable
var61
-1
2
Atom done(p398)
NegatedAtom done(p398)
end_variable
begin_variable
var58
-1
2
Atom observed(p399)
NegatedAtom observed(p399)
end_variable
begin_variable
var59
-1
2
Atom done(p399)
NegatedAtom done(p399)
end_variable
begin_variable
var56
-1
2
Atom observed(p407)
NegatedAtom observed(p407)
end_variable
begin_variable
var57
-1
2
Atom done(p407)
NegatedAtom done(p407)
end_variable
begin_variable
var54
-1
2
Atom observed(p408)
NegatedAtom observed(p408)
end_variable
begin_variable
var55
-1
2
Atom done(p408)
NegatedAtom done(p408)
end_variable
begin_variable
var52
-1
2
Atom observed(p409)
NegatedAtom observed(p409)
end_variable
begin_variable
var53
-1
2
Atom done(p409)
NegatedAtom done(p409)
end_variable
begin_variable
var50
-1
2
Atom observed(p410)
NegatedAtom observed(p410)
end_variable
begin_variable
var51
-1
2
Atom done(p410)
NegatedAtom done(p410)
end_variable
begin_variable
var48
-1
2
Atom observed(p411)
NegatedAtom observed(p411)
end_variable
begin_variable
var49
-1
2
Atom done(p411)
NegatedAtom done(p411)
end_variable
begin_variable
var46
-1
2
Atom observed(p412)
NegatedAtom observed(p412)
end_variable
begin_variable
var47
-1
2
Atom done(p412)
NegatedAtom done(p412)
end_variable
begin_variable
var44
-1
2
Atom observed(p413)
NegatedAtom observed(p413)
end_variable
begin_variable
var45
-1
2
Atom done(p413)
NegatedAtom done(p413)
end_variable
begin_variable
var42
-1
2
Atom observed(p414)
NegatedAtom observed(p414)
end_variable
begin_variable
var43
-1
2
Atom done(p414)
NegatedAtom done(p414)
end_variable
begin_variable
var40
-1
2
Atom observed(p415)
NegatedAtom observed(p415)
end_variable
begin_variable
var41
-1
2
Atom done(p415)
NegatedAtom done(p415)
end_variable
begin_variable
var38
-1
2
Atom observed(p416)
NegatedAtom observed(p416)
end_variable
begin_variable
var39
-1
2
Atom done(p416)
NegatedAtom done(p416)
end_variable
begin_variable
var36
-1
2
Atom observed(p417)
NegatedAtom observed(p417)
end_variable
begin_variable
var37
-1
2
Atom done(p417)
NegatedAtom done(p417)
end_variable
begin_variable
var34
-1
2
Atom observed(p418)
NegatedAtom observed(p418)
end_variable
begin_variable
var35
-1
2
Atom done(p418)
NegatedAtom done(p418)
end_variable
begin_variable
var32
-1
2
Atom observed(p419)
NegatedAtom observed(p419)
end_variable
begin_variable
var33
-1
2
Atom done(p419)
NegatedAtom done(p419)
end_variable
begin_variable
var30
-1
2
Atom observed(p420)
NegatedAtom observed(p420)
end_variable
begin_variable
var31
-1
2
Atom done(p420)
NegatedAtom done(p420)
end_variable
begin_variable
var28
-1
2
Atom observed(p421)
NegatedAtom observed(p421)
end_variable
begin_variable
var29
-1
2
Atom done(p421)
NegatedAtom done(p421)
end_variable
begin_variable
var26
-1
2
Atom observed(p422)
NegatedAtom observed(p422)
end_variable
begin_variable
var27
-1
2
Atom done(p422)
NegatedAtom done(p422)
end_variable
begin_variable
var24
-1
2
Atom observed(p423)
NegatedAtom observed(p423)
end_variable
begin_variable
var25
-1
2
Atom done(p423)
NegatedAtom done(p423)
end_variable
begin_variable
var22
-1
2
Atom observed(p424)
NegatedAtom observed(p424)
end_variable
begin_variable
var23
-1
2
Atom done(p424)
NegatedAtom done(p424)
end_variable
begin_variable
var20
-1
2
Atom observed(p45)
NegatedAtom observed(p45)
end_variable
begin_variable
var21
-1
2
Atom done(p45)
NegatedAtom done(p45)
end_variable
begin_variable
var18
-1
2
Atom observed(p46)
NegatedAtom observed(p46)
end_variable
begin_variable
var19
-1
2
Atom done(p46)
NegatedAtom done(p46)
end_variable
begin_variable
var16
-1
2
Atom observed(p47)
NegatedAtom observed(p47)
end_variable
begin_variable
var17
-1
2
Atom done(p47)
NegatedAtom done(p47)
end_variable
begin_variable
var14
-1
2
Atom observed(p48)
NegatedAtom observed(p48)
end_variable
begin_variable
var15
-1
2
Atom done(p48)
NegatedAtom done(p48)
end_variable
begin_variable
var12
-1
2
Atom observed(p49)
NegatedAtom observed(p49)
end_variable
begin_variable
var13
-1
2
Atom done(p49)
NegatedAtom done(p49)
end_variable
begin_variable
var10
-1
2
Atom observed(p72)
NegatedAtom observed(p72)
end_variable
begin_variable
var11
-1
2
Atom done(p72)
NegatedAtom done(p72)
end_variable
begin_variable
var8
-1
2
Atom observed(p73)
NegatedAtom observed(p73)
end_variable
begin_variable
var9
-1
2
Atom done(p73)
NegatedAtom done(p73)
end_variable
begin_variable
var6
-1
2
Atom observed(p74)
NegatedAtom observed(p74)
end_variable
begin_variable
var7
-1
2
Atom done(p74)
NegatedAtom done(p74)
end_variable
begin_variable
var4
-1
2
Atom observed(p98)
NegatedAtom observed(p98)
end_variable
begin_variable
var5
-1
2
Atom done(p98)
NegatedAtom done(p98)
end_variable
begin_variable
var2
-1
2
Atom observed(p99)
NegatedAtom observed(p99)
end_variable
begin_variable
var3
-1
2
Atom done(p99)
NegatedAtom done(p99)
end_variable
5699
begin_mutex_group
fw
2
0 1
3 0
end_mutex_group
begin_mutex_group
fw
2
0 1
5 0
end_mutex_group
begin_mutex_group
fw
2
0 1
7 0
end_mutex_group
begin_mutex_group
fw
2
0 1
9 0
end_mutex_group
begin_mutex_group
fw
2
0 1
11 0
end_mutex_group
begin_mutex_group
fw
2
0 1
13 0
end_mutex_group
begin_mutex_group
fw
2
0 1
15 0
end_mutex_group
begin_mutex_group
fw
2
0 1
17 0
end_mutex_group
begin_mutex_group
fw
2
0 1
19 0
end_mutex_group
begin_mutex_group
fw
2
0 1
21 0
end_mutex_group
begin_mutex_group
fw
2
0 1
23 0
end_mutex_group
begin_mutex_group
fw
2
0 1
25 0
end_mutex_group
begin_mutex_group
fw
2
0 1
27 0
end_mutex_group
begin_mutex_group
fw
2
0 1
29 0
end_mutex_group
begin_mutex_group
fw
2
0 1
31 0
end_mutex_group
begin_mutex_group
fw
2
0 1
33 0
end_mutex_group
begin_mutex_group
fw
2
0 1
35 0
end_mutex_group
begin_mutex_group
fw
2
0 1
37 0
end_mutex_group
begin_mutex_group
fw
2
0 1
39 0
end_mutex_group
begin_mutex_group
fw
2
0 1
41 0
end_mutex_group
begin_mutex_group
fw
2
0 1
43 0
end_mutex_group
begin_mutex_group
fw
2
0 1
45 0
end_mutex_group
begin_mutex_group
fw
2
0 1
47 0
end_mutex_group
begin_mutex_group
fw
2
0 1
49 0
end_mutex_group
begin_mutex_group
fw
2
0 1
51 0
end_mutex_group
begin_mutex_group
fw
2
0 1
53 0
end_mutex_group
begin_mutex_group
fw
2
0 1
55 0
end_mutex_group
begin_mutex_group
fw
2
0 1
57 0
end_mutex_group
begin_mutex_group
fw
2
0 1
59 0
end_mutex_group
begin_mutex_group
fw
2
0 1
61 0
end_mutex_group
begin_mutex_group
fw
2
0 1
63 0
end_mutex_group
begin_mutex_group
fw
2
0 1
65 0
end_mutex_group
begin_mutex_group
fw
2
0 1
67 0
end_mutex_group
begin_mutex_group
fw
2
0 1
69 0
end_mutex_group
begin_mutex_group
fw
2
0 1
71 0
end_mutex_group
begin_mutex_group
fw
2
0 1
73 0
end_mutex_group
begin_mutex_group
fw
2
0 1
75 0
end_mutex_group
begin_mutex_group
fw
2
0 1
77 0
end_mutex_group
begin_mutex_group
fw
2
0 1
79 0
end_mutex_group
begin_mutex_group
fw
2
0 1
81 0
end_mutex_group
begin_mutex_group
fw
2
0 1
83 0
end_mutex_group
begin_mutex_group
fw
2
0 1
85 0
end_mutex_group
begin_mutex_group
fw
2
0 1
87 0
end_mutex_group
begin_mutex_group
fw
2
0 1
89 0
end_mutex_group
begin_mutex_group
fw
2
0 1
91 0
end_mutex_group
begin_mutex_group
fw
2
0 1
93 0
end_mutex_group
begin_mutex_group
fw
2
0 1
95 0
end_mutex_group
begin_mutex_group
fw
2
0 1
97 0
end_mutex_group
begin_mutex_group
fw
2
0 1
99 0
end_mutex_group
begin_mutex_group
fw
2
0 1
101 0
end_mutex_group
begin_mutex_group
fw
2
0 1
103 0
end_mutex_group
begin_mutex_group
fw
2
0 1
105 0
end_mutex_group
begin_mutex_group
fw
2
0 1
107 0
end_mutex_group
begin_mutex_group
fw
2
0 1
109 0
end_mutex_group
begin_mutex_group
fw
2
0 1
111 0
end_mutex_group
begin_mutex_group
fw
2
0 1
113 0
end_mutex_group
begin_mutex_group
fw
2
0 1
115 0
end_mutex_group
begin_mutex_group
fw
2
0 1
117 0
end_mutex_group
begin_mutex_group
fw
2
0 1
119 0
end_mutex_group
begin_mutex_group
fw
2
0 1
121 0
end_mutex_group
begin_mutex_group
fw
2
0 1
123 0
end_mutex_group
begin_mutex_group
fw
2
0 1
125 0
end_mutex_group
begin_mutex_group
fw
2
0 1
127 0
end_mutex_group
begin_mutex_group
fw
2
0 1
129 0
end_mutex_group
begin_mutex_group
fw
2
0 1
131 0
end_mutex_group
begin_mutex_group
fw
2
0 1
133 0
end_mutex_group
begin_mutex_group
fw
2
0 1
135 0
end_mutex_group
begin_mutex_group
fw
2
0 1
137 0
end_mutex_group
begin_mutex_group
fw
2
0 1
139 0
end_mutex_group
begin_mutex_group
fw
2
0 1
141 0
end_mutex_group
begin_mutex_group
fw
2
0 1
143 0
end_mutex_group
begin_mutex_group
fw
2
0 1
145 0
end_mutex_group
begin_mutex_group
fw
2
0 1
147 0
end_mutex_group
begin_mutex_group
fw
2
0 1
149 0
end_mutex_group
begin_mutex_group
bw
2
0 0
1 1
end_mutex_group
begin_mutex_group
bw
2
0 0
1 2
end_mutex_group
begin_mutex_group
bw
2
0 0
1 3
end_mutex_group
begin_mutex_group
bw
2
0 0
1 4
end_mutex_group
begin_mutex_group
bw
2
0 0
1 5
end_mutex_group
begin_mutex_group
bw
2
0 0
1 6
end_mutex_group
begin_mutex_group
bw
2
0 0
1 7
end_mutex_group
begin_mutex_group
bw
2
0 0
1 8
end_mutex_group
begin_mutex_group
bw
2
0 0
1 9
end_mutex_group
begin_mutex_group
bw
2
0 0
1 10
end_mutex_group
begin_mutex_group
bw
2
0 0
1 11
end_mutex_group
begin_mutex_group
bw
2
0 0
1 12
end_mutex_group
begin_mutex_group
bw
2
0 0
1 13
end_mutex_group
begin_mutex_group
bw
2
0 0
1 14
end_mutex_group
begin_mutex_group
bw
2
0 0
1 15
end_mutex_group
begin_mutex_group
bw
2
0 0
1 16
end_mutex_group
begin_mutex_group
bw
2
0 0
1 17
end_mutex_group
begin_mutex_group
bw
2
0 0
1 18
end_mutex_group
begin_mutex_group
bw
2
0 0
1 19
end_mutex_group
begin_mutex_group
bw
2
0 0
1 20
end_mutex_group
begin_mutex_group
bw
2
0 0
1 21
end_mutex_group
begin_mutex_group
bw
2
0 0
1 22
end_mutex_group
begin_mutex_group
bw
2
0 0
1 23
end_mutex_group
begin_mutex_group
bw
2
0 0
1 24
end_mutex_group
begin_mutex_group
bw
2
0 0
1 25
end_mutex_group
begin_mutex_group
bw
2
0 0
1 26
end_mutex_group
begin_mutex_group
bw
2
0 0
1 27
end_mutex_group
begin_mutex_group
bw
2
0 0
1 28
end_mutex_group
begin_mutex_group
bw
2
0 0
1 29
end_mutex_group
begin_mutex_group
bw
2
0 0
1 30
end_mutex_group
begin_mutex_group
bw
2
0 0
1 31
end_mutex_group
begin_mutex_group
bw
2
0 0
1 32
end_mutex_group
begin_mutex_group
bw
2
0 0
1 33
end_mutex_group
begin_mutex_group
bw
2
0 0
1 34
end_mutex_group
begin_mutex_group
bw
2
0 0
1 35
end_mutex_group
begin_mutex_group
bw
2
0 0
1 36
end_mutex_group
begin_mutex_group
bw
2
0 0
1 37
end_mutex_group
begin_mutex_group
bw
2
0 0
1 38
end_mutex_group
begin_mutex_group
bw
2
0 0
1 39
end_mutex_group
begin_mutex_group
bw
2
0 0
1 40
end_mutex_group
begin_mutex_group
bw
2
0 0
1 41
end_mutex_group
begin_mutex_group
bw
2
0 0
1 42
end_mutex_group
begin_mutex_group
bw
2
0 0
1 43
end_mutex_group
begin_mutex_group
bw
2
0 0
1 44
end_mutex_group
begin_mutex_group
bw
2
0 0
1 45
end_mutex_group
begin_mutex_group
bw
2
0 0
1 46
end_mutex_group
begin_mutex_group
bw
2
0 0
1 47
end_mutex_group
begin_mutex_group
bw
2
0 0
1 48
end_mutex_group
begin_mutex_group
bw
2
0 0
1 49
end_mutex_group
begin_mutex_group
bw
2
0 0
1 50
end_mutex_group
begin_mutex_group
bw
2
0 0
1 51
end_mutex_group
begin_mutex_group
bw
2
0 0
1 52
end_mutex_group
begin_mutex_group
bw
2
0 0
1 53
end_mutex_group
begin_mutex_group
bw
2
0 0
1 54
end_mutex_group
begin_mutex_group
bw
2
0 0
1 55
end_mutex_group
begin_mutex_group
bw
2
0 0
1 56
end_mutex_group
begin_mutex_group
bw
2
0 0
1 57
end_mutex_group
begin_mutex_group
bw
2
0 0
1 58
end_mutex_group
begin_mutex_group
bw
2
0 0
1 59
end_mutex_group
begin_mutex_group
bw
2
0 0
1 60
end_mutex_group
begin_mutex_group
bw
2
0 0
1 61
end_mutex_group
begin_mutex_group
bw
2
0 0
1 62
end_mutex_group
begin_mutex_group
bw
2
0 0
1 63
end_mutex_group
begin_mutex_group
bw
2
0 0
1 64
end_mutex_group
begin_mutex_group
bw
2
0 0
1 65
end_mutex_group
begin_mutex_group
bw
2
0 0
1 66
end_mutex_group
begin_mutex_group
bw
2
0 0
1 67
end_mutex_group
begin_mutex_group
bw
2
0 0
1 68
end_mutex_group
begin_mutex_group
bw
2
0 0
1 69
end_mutex_group
begin_mutex_group
bw
2
0 0
1 70
end_mutex_group
begin_mutex_group
bw
2
0 0
1 71
end_mutex_group
begin_mutex_group
bw
2
0 0
1 72
end_mutex_group
begin_mutex_group
bw
2
0 0
1 73
end_mutex_group
begin_mutex_group
bw
2
0 0
1 74
end_mutex_group
begin_mutex_group
bw
2
0 0
1 75
end_mutex_group
begin_mutex_group
bw
2
1 1
3 0
end_mutex_group
begin_mutex_group
bw
2
1 1
5 0
end_mutex_group
begin_mutex_group
bw
2
1 1
7 0
end_mutex_group
begin_mutex_group
bw
2
1 1
9 0
end_mutex_group
begin_mutex_group
bw
2
1 1
11 0
end_mutex_group
begin_mutex_group
bw
2
1 1
13 0
end_mutex_group
begin_mutex_group
bw
2
1 1
15 0
end_mutex_group
begin_mutex_group
bw
2
1 1
17 0
end_mutex_group
begin_mutex_group
bw
2
1 1
19 0
end_mutex_group
begin_mutex_group
bw
2
1 1
21 0
end_mutex_group
begin_mutex_group
bw
2
1 1
23 0
end_mutex_group
begin_mutex_group
bw
2
1 1
25 0
end_mutex_group
begin_mutex_group
bw
2
1 1
27 0
end_mutex_group
begin_mutex_group
bw
2
1 1
29 0
end_mutex_group
begin_mutex_group
bw
2
1 1
31 0
end_mutex_group
begin_mutex_group
bw
2
1 1
33 0
end_mutex_group
begin_mutex_group
bw
2
1 1
35 0
end_mutex_group
begin_mutex_group
bw
2
1 1
37 0
end_mutex_group
begin_mutex_group
bw
2
1 1
39 0
end_mutex_group
begin_mutex_group
bw
2
1 1
41 0
end_mutex_group
begin_mutex_group
bw
2
1 1
43 0
end_mutex_group
begin_mutex_group
bw
2
1 1
45 0
end_mutex_group
begin_mutex_group
bw
2
1 1
47 0
end_mutex_group
begin_mutex_group
bw
2
1 1
49 0
end_mutex_group
begin_mutex_group
bw
2
1 1
51 0
end_mutex_group
begin_mutex_group
bw
2
1 1
53 0
end_mutex_group
begin_mutex_group
bw
2
1 1
55 0
end_mutex_group
begin_mutex_group
bw
2
1 1
57 0
end_mutex_group
begin_mutex_group
bw
2
1 1
59 0
end_mutex_group
begin_mutex_group
bw
2
1 1
61 0
end_mutex_group
begin_mutex_group
bw
2
1 1
63 0
end_mutex_group
begin_mutex_group
bw
2
1 1
65 0
end_mutex_group
begin_mutex_group
bw
2
1 1
67 0
end_mutex_group
begin_mutex_group
bw
2
1 1
69 0
end_mutex_group
begin_mutex_group
bw
2
1 1
71 0
end_mutex_group
begin_mutex_group
bw
2
1 1
73 0
end_mutex_group
begin_mutex_group
bw
2
1 1
75 0
end_mutex_group
begin_mutex_group
bw
2
1 1
77 0
end_mutex_group
begin_mutex_group
bw
2
1 1
79 0
end_mutex_group
begin_mutex_group
bw
2
1 1
81 0
end_mutex_group
begin_mutex_group
bw
2
1 1
83 0
end_mutex_group
begin_mutex_group
bw
2
1 1
85 0
end_mutex_group
begin_mutex_group
bw
2
1 1
87 0
end_mutex_group
begin_mutex_group
bw
2
1 1
89 0
end_mutex_group
begin_mutex_group
bw
2
1 1
91 0
end_mutex_group
begin_mutex_group
bw
2
1 1
93 0
end_mutex_group
begin_mutex_group
bw
2
1 1
95 0
end_mutex_group
begin_mutex_group
bw
2
1 1
97 0
end_mutex_group
begin_mutex_group
bw
2
1 1
99 0
end_mutex_group
begin_mutex_group
bw
2
1 1
101 0
end_mutex_group
begin_mutex_group
bw
2
1 1
103 0
end_mutex_group
begin_mutex_group
bw
2
1 1
105 0
end_mutex_group
begin_mutex_group
bw
2
1 1
107 0
end_mutex_group
begin_mutex_group
bw
2
1 1
109 0
end_mutex_group
begin_mutex_group
bw
2
1 1
111 0
end_mutex_group
begin_mutex_group
bw
2
1 1
113 0
end_mutex_group
begin_mutex_group
bw
2
1 1
115 0
end_mutex_group
begin_mutex_group
bw
2
1 1
117 0
end_mutex_group
begin_mutex_group
bw
2
1 1
119 0
end_mutex_group
begin_mutex_group
bw
2
1 1
121 0
end_mutex_group
begin_mutex_group
bw
2
1 1
123 0
end_mutex_group
begin_mutex_group
bw
2
1 1
125 0
end_mutex_group
begin_mutex_group
bw
2
1 1
127 0
end_mutex_group
begin_mutex_group
bw
2
1 1
129 0
end_mutex_group
begin_mutex_group
bw
2
1 1
131 0
end_mutex_group
begin_mutex_group
bw
2
1 1
133 0
end_mutex_group
begin_mutex_group
bw
2
1 1
135 0
end_mutex_group
begin_mutex_group
bw
2
1 1
137 0
end_mutex_group
begin_mutex_group
bw
2
1 1
139 0
end_mutex_group
begin_mutex_group
bw
2
1 1
141 0
end_mutex_group
begin_mutex_group
bw
2
1 1
143 0
end_mutex_group
begin_mutex_group
bw
2
1 1
145 0
end_mutex_group
begin_mutex_group
bw
2
1 1
147 0
end_mutex_group
begin_mutex_group
bw
2
1 1
149 0
end_mutex_group
begin_mutex_group
bw
2
1 2
3 0
end_mutex_group
begin_mutex_group
bw
2
1 2
5 0
end_mutex_group
begin_mutex_group
bw
2
1 2
7 0
end_mutex_group
begin_mutex_group
bw
2
1 2
9 0
end_mutex_group
begin_mutex_group
bw
2
1 2
11 0
end_mutex_group
begin_mutex_group
bw
2
1 2
13 0
end_mutex_group
begin_mutex_group
bw
2
1 2
15 0
end_mutex_group
begin_mutex_group
bw
2
1 2
17 0
end_mutex_group
begin_mutex_group
bw
2
1 2
19 0
end_mutex_group
begin_mutex_group
bw
2
1 2
21 0
end_mutex_group
begin_mutex_group
bw
2
1 2
23 0
end_mutex_group
begin_mutex_group
bw
2
1 2
25 0
end_mutex_group
begin_mutex_group
bw
2
1 2
27 0
end_mutex_group
begin_mutex_group
bw
2
1 2
29 0
end_mutex_group
begin_mutex_group
bw
2
1 2
31 0
end_mutex_group
begin_mutex_group
bw
2
1 2
33 0
end_mutex_group
begin_mutex_group
bw
2
1 2
35 0
end_mutex_group
begin_mutex_group
bw
2
1 2
37 0
end_mutex_group
begin_mutex_group
bw
2
1 2
39 0
end_mutex_group
begin_mutex_group
bw
2
1 2
41 0
end_mutex_group
begin_mutex_group
bw
2
1 2
43 0
end_mutex_group
begin_mutex_group
bw
2
1 2
45 0
end_mutex_group
begin_mutex_group
bw
2
1 2
47 0
end_mutex_group
begin_mutex_group
bw
2
1 2
49 0
end_mutex_group
begin_mutex_group
bw
2
1 2
51 0
end_mutex_group
begin_mutex_group
bw
2
1 2
53 0
end_mutex_group
begin_mutex_group
bw
2
1 2
55 0
end_mutex_group
begin_mutex_group
bw
2
1 2
57 0
end_mutex_group
begin_mutex_group
bw
2
1 2
59 0
end_mutex_group
begin_mutex_group
bw
2
1 2
61 0
end_mutex_group
begin_mutex_group
bw
2
1 2
63 0
end_mutex_group
begin_mutex_group
bw
2
1 2
65 0
end_mutex_group
begin_mutex_group
bw
2
1 2
67 0
end_mutex_group
begin_mutex_group
bw
2
1 2
69 0
end_mutex_group
begin_mutex_group
bw
2
1 2
71 0
end_mutex_group
begin_mutex_group
bw
2
1 2
73 0
end_mutex_group
begin_mutex_group
bw
2
1 2
75 0
end_mutex_group
begin_mutex_group
bw
2
1 2
77 0
end_mutex_group
begin_mutex_group
bw
2
1 2
79 0
end_mutex_group
begin_mutex_group
bw
2
1 2
81 0
end_mutex_group
begin_mutex_group
bw
2
1 2
83 0
end_mutex_group
begin_mutex_group
bw
2
1 2
85 0
end_mutex_group
begin_mutex_group
bw
2
1 2
87 0
end_mutex_group
begin_mutex_group
bw
2
1 2
89 0
end_mutex_group
begin_mutex_group
bw
2
1 2
91 0
end_mutex_group
begin_mutex_group
bw
2
1 2
93 0
end_mutex_group
begin_mutex_group
bw
2
1 2
95 0
end_mutex_group
begin_mutex_group
bw
2
1 2
97 0
end_mutex_group
begin_mutex_group
bw
2
1 2
99 0
end_mutex_group
begin_mutex_group
bw
2
1 2
101 0
end_mutex_group
begin_mutex_group
bw
2
1 2
103 0
end_mutex_group
begin_mutex_group
bw
2
1 2
105 0
end_mutex_group
begin_mutex_group
bw
2
1 2
107 0
end_mutex_group
begin_mutex_group
bw
2
1 2
109 0
end_mutex_group
begin_mutex_group
bw
2
1 2
111 0
end_mutex_group
begin_mutex_group
bw
2
1 2
113 0
end_mutex_group
begin_mutex_group
bw
2
1 2
115 0
end_mutex_group
begin_mutex_group
bw
2
1 2
117 0
end_mutex_group
begin_mutex_group
bw
2
1 2
119 0
end_mutex_group
begin_mutex_group
bw
2
1 2
121 0
end_mutex_group
begin_mutex_group
bw
2
1 2
123 0
end_mutex_group
begin_mutex_group
bw
2
1 2
125 0
end_mutex_group
begin_mutex_group
bw
2
1 2
127 0
end_mutex_group
begin_mutex_group
bw
2
1 2
129 0
end_mutex_group
begin_mutex_group
bw
2
1 2
131 0
end_mutex_group
begin_mutex_group
bw
2
1 2
133 0
end_mutex_group
begin_mutex_group
bw
2
1 2
135 0
end_mutex_group
begin_mutex_group
bw
2
1 2
137 0
end_mutex_group
begin_mutex_group
bw
2
1 2
139 0
end_mutex_group
begin_mutex_group
bw
2
1 2
141 0
end_mutex_group
begin_mutex_group
bw
2
1 2
143 0
end_mutex_group
begin_mutex_group
bw
2
1 2
145 0
end_mutex_group
begin_mutex_group
bw
2
1 2
147 0
end_mutex_group
begin_mutex_group
bw
2
1 2
149 0
end_mutex_group
begin_mutex_group
bw
2
1 3
3 0
end_mutex_group
begin_mutex_group
bw
2
1 3
5 0
end_mutex_group
begin_mutex_group
bw
2
1 3
7 0
end_mutex_group
begin_mutex_group
bw
2
1 3
9 0
end_mutex_group
begin_mutex_group
bw
2
1 3
11 0
end_mutex_group
begin_mutex_group
bw
2
1 3
13 0
end_mutex_group
begin_mutex_group
bw
2
1 3
15 0
end_mutex_group
begin_mutex_group
bw
2
1 3
17 0
end_mutex_group
begin_mutex_group
bw
2
1 3
19 0
end_mutex_group
begin_mutex_group
bw
2
1 3
21 0
end_mutex_group
begin_mutex_group
bw
2
1 3
23 0
end_mutex_group
begin_mutex_group
bw
2
1 3
25 0
end_mutex_group
begin_mutex_group
bw
2
1 3
27 0
end_mutex_group
begin_mutex_group
bw
2
1 3
29 0
end_mutex_group
begin_mutex_group
bw
2
1 3
31 0
end_mutex_group
begin_mutex_group
bw
2
1 3
33 0
end_mutex_group
begin_mutex_group
bw
2
1 3
35 0
end_mutex_group
begin_mutex_group
bw
2
1 3
37 0
end_mutex_group
begin_mutex_group
bw
2
1 3
39 0
end_mutex_group
begin_mutex_group
bw
2
1 3
41 0
end_mutex_group
begin_mutex_group
bw
2
1 3
43 0
end_mutex_group
begin_mutex_group
bw
2
1 3
45 0
end_mutex_group
begin_mutex_group
bw
2
1 3
47 0
end_mutex_group
begin_mutex_group
bw
2
1 3
49 0
end_mutex_group
begin_mutex_group
bw
2
1 3
51 0
end_mutex_group
begin_mutex_group
bw
2
1 3
53 0
end_mutex_group
begin_mutex_group
bw
2
1 3
55 0
end_mutex_group
begin_mutex_group
bw
2
1 3
57 0
end_mutex_group
begin_mutex_group
bw
2
1 3
59 0
end_mutex_group
begin_mutex_group
bw
2
1 3
61 0
end_mutex_group
begin_mutex_group
bw
2
1 3
63 0
end_mutex_group
begin_mutex_group
bw
2
1 3
65 0
end_mutex_group
begin_mutex_group
bw
2
1 3
67 0
end_mutex_group
begin_mutex_group
bw
2
1 3
69 0
end_mutex_group
begin_mutex_group
bw
2
1 3
71 0
end_mutex_group
begin_mutex_group
bw
2
1 3
73 0
end_mutex_group
begin_mutex_group
bw
2
1 3
75 0
end_mutex_group
begin_mutex_group
bw
2
1 3
77 0
end_mutex_group
begin_mutex_group
bw
2
1 3
79 0
end_mutex_group
begin_mutex_group
bw
2
1 3
81 0
end_mutex_group
begin_mutex_group
bw
2
1 3
83 0
end_mutex_group
begin_mutex_group
bw
2
1 3
85 0
end_mutex_group
begin_mutex_group
bw
2
1 3
87 0
end_mutex_group
begin_mutex_group
bw
2
1 3
89 0
end_mutex_group
begin_mutex_group
bw
2
1 3
91 0
end_mutex_group
begin_mutex_group
bw
2
1 3
93 0
end_mutex_group
begin_mutex_group
bw
2
1 3
95 0
end_mutex_group
begin_mutex_group
bw
2
1 3
97 0
end_mutex_group
begin_mutex_group
bw
2
1 3
99 0
end_mutex_group
begin_mutex_group
bw
2
1 3
101 0
end_mutex_group
begin_mutex_group
bw
2
1 3
103 0
end_mutex_group
begin_mutex_group
bw
2
1 3
105 0
end_mutex_group
begin_mutex_group
bw
2
1 3
107 0
end_mutex_group
begin_mutex_group
bw
2
1 3
109 0
end_mutex_group
begin_mutex_group
bw
2
1 3
111 0
end_mutex_group
begin_mutex_group
bw
2
1 3
113 0
end_mutex_group
begin_mutex_group
bw
2
1 3
115 0
end_mutex_group
begin_mutex_group
bw
2
1 3
117 0
end_mutex_group
begin_mutex_group
bw
2
1 3
119 0
end_mutex_group
begin_mutex_group
bw
2
1 3
121 0
end_mutex_group
begin_mutex_group
bw
2
1 3
123 0
end_mutex_group
begin_mutex_group
bw
2
1 3
125 0
end_mutex_group
begin_mutex_group
bw
2
1 3
127 0
end_mutex_group
begin_mutex_group
bw
2
1 3
129 0
end_mutex_group
begin_mutex_group
bw
2
1 3
131 0
end_mutex_group
begin_mutex_group
bw
2
1 3
133 0
end_mutex_group
begin_mutex_group
bw
2
1 3
135 0
end_mutex_group
begin_mutex_group
bw
2
1 3
137 0
end_mutex_group
begin_mutex_group
bw
2
1 3
139 0
end_mutex_group
begin_mutex_group
bw
2
1 3
141 0
end_mutex_group
begin_mutex_group
bw
2
1 3
143 0
end_mutex_group
begin_mutex_group
bw
2
1 3
145 0
end_mutex_group
begin_mutex_group
bw
2
1 3
147 0
end_mutex_group
begin_mutex_group
bw
2
1 3
149 0
end_mutex_group
begin_mutex_group
bw
2
1 4
3 0
end_mutex_group
begin_mutex_group
bw
2
1 4
5 0
end_mutex_group
begin_mutex_group
bw
2
1 4
7 0
end_mutex_group
begin_mutex_group
bw
2
1 4
9 0
end_mutex_group
begin_mutex_group
bw
2
1 4
11 0
end_mutex_group
begin_mutex_group
bw
2
1 4
13 0
end_mutex_group
begin_mutex_group
bw
2
1 4
15 0
end_mutex_group
begin_mutex_group
bw
2
1 4
17 0
end_mutex_group
begin_mutex_group
bw
2
1 4
19 0
end_mutex_group
begin_mutex_group
bw
2
1 4
21 0
end_mutex_group
begin_mutex_group
bw
2
1 4
23 0
end_mutex_group
begin_mutex_group
bw
2
1 4
25 0
end_mutex_group
begin_mutex_group
bw
2
1 4
27 0
end_mutex_group
begin_mutex_group
bw
2
1 4
29 0
end_mutex_group
begin_mutex_group
bw
2
1 4
31 0
end_mutex_group
begin_mutex_group
bw
2
1 4
33 0
end_mutex_group
begin_mutex_group
bw
2
1 4
35 0
end_mutex_group
begin_mutex_group
bw
2
1 4
37 0
end_mutex_group
begin_mutex_group
bw
2
1 4
39 0
end_mutex_group
begin_mutex_group
bw
2
1 4
41 0
end_mutex_group
begin_mutex_group
bw
2
1 4
43 0
end_mutex_group
begin_mutex_group
bw
2
1 4
45 0
end_mutex_group
begin_mutex_group
bw
2
1 4
47 0
end_mutex_group
begin_mutex_group
bw
2
1 4
49 0
end_mutex_group
begin_mutex_group
bw
2
1 4
51 0
end_mutex_group
begin_mutex_group
bw
2
1 4
53 0
end_mutex_group
begin_mutex_group
bw
2
1 4
55 0
end_mutex_group
begin_mutex_group
bw
2
1 4
57 0
end_mutex_group
begin_mutex_group
bw
2
1 4
59 0
end_mutex_group
begin_mutex_group
bw
2
1 4
61 0
end_mutex_group
begin_mutex_group
bw
2
1 4
63 0
end_mutex_group
begin_mutex_group
bw
2
1 4
65 0
end_mutex_group
begin_mutex_group
bw
2
1 4
67 0
end_mutex_group
begin_mutex_group
bw
2
1 4
69 0
end_mutex_group
begin_mutex_group
bw
2
1 4
71 0
end_mutex_group
begin_mutex_group
bw
2
1 4
73 0
end_mutex_group
begin_mutex_group
bw
2
1 4
75 0
end_mutex_group
begin_mutex_group
bw
2
1 4
77 0
end_mutex_group
begin_mutex_group
bw
2
1 4
79 0
end_mutex_group
begin_mutex_group
bw
2
1 4
81 0
end_mutex_group
begin_mutex_group
bw
2
1 4
83 0
end_mutex_group
begin_mutex_group
bw
2
1 4
85 0
end_mutex_group
begin_mutex_group
bw
2
1 4
87 0
end_mutex_group
begin_mutex_group
bw
2
1 4
89 0
end_mutex_group
begin_mutex_group
bw
2
1 4
91 0
end_mutex_group
begin_mutex_group
bw
2
1 4
93 0
end_mutex_group
begin_mutex_group
bw
2
1 4
95 0
end_mutex_group
begin_mutex_group
bw
2
1 4
97 0
end_mutex_group
begin_mutex_group
bw
2
1 4
99 0
end_mutex_group
begin_mutex_group
bw
2
1 4
101 0
end_mutex_group
begin_mutex_group
bw
2
1 4
103 0
end_mutex_group
begin_mutex_group
bw
2
1 4
105 0
end_mutex_group
begin_mutex_group
bw
2
1 4
107 0
end_mutex_group
begin_mutex_group
bw
2
1 4
109 0
end_mutex_group
begin_mutex_group
bw
2
1 4
111 0
end_mutex_group
begin_mutex_group
bw
2
1 4
113 0
end_mutex_group
begin_mutex_group
bw
2
1 4
115 0
end_mutex_group
begin_mutex_group
bw
2
1 4
117 0
end_mutex_group
begin_mutex_group
bw
2
1 4
119 0
end_mutex_group
begin_mutex_group
bw
2
1 4
121 0
end_mutex_group
begin_mutex_group
bw
2
1 4
123 0
end_mutex_group
begin_mutex_group
bw
2
1 4
125 0
end_mutex_group
begin_mutex_group
bw
2
1 4
127 0
end_mutex_group
begin_mutex_group
bw
2
1 4
129 0
end_mutex_group
begin_mutex_group
bw
2
1 4
131 0
end_mutex_group
begin_mutex_group
bw
2
1 4
133 0
end_mutex_group
begin_mutex_group
bw
2
1 4
135 0
end_mutex_group
begin_mutex_group
bw
2
1 4
137 0
end_mutex_group
begin_mutex_group
bw
2
1 4
139 0
end_mutex_group
begin_mutex_group
bw
2
1 4
141 0
end_mutex_group
begin_mutex_group
bw
2
1 4
143 0
end_mutex_group
begin_mutex_group
bw
2
1 4
145 0
end_mutex_group
begin_mutex_group
bw
2
1 4
147 0
end_mutex_group
begin_mutex_group
bw
2
1 4
149 0
end_mutex_group
begin_mutex_group
bw
2
1 5
3 0
end_mutex_group
begin_mutex_group
bw
2
1 5
5 0
end_mutex_group
begin_mutex_group
bw
2
1 5
7 0
end_mutex_group
begin_mutex_group
bw
2
1 5
9 0
end_mutex_group
begin_mutex_group
bw
2
1 5
11 0
end_mutex_group
begin_mutex_group
bw
2
1 5
13 0
end_mutex_group
begin_mutex_group
bw
2
1 5
15 0
end_mutex_group
begin_mutex_group
bw
2
1 5
17 0
end_mutex_group
begin_mutex_group
bw
2
1 5
19 0
end_mutex_group
begin_mutex_group
bw
2
1 5
21 0
end_mutex_group
begin_mutex_group
bw
2
1 5
23 0
end_mutex_group
begin_mutex_group
bw
2
1 5
25 0
end_mutex_group
begin_mutex_group
bw
2
1 5
27 0
end_mutex_group
begin_mutex_group
bw
2
1 5
29 0
end_mutex_group
begin_mutex_group
bw
2
1 5
31 0
end_mutex_group
begin_mutex_group
bw
2
1 5
33 0
end_mutex_group
begin_mutex_group
bw
2
1 5
35 0
end_mutex_group
begin_mutex_group
bw
2
1 5
37 0
end_mutex_group
begin_mutex_group
bw
2
1 5
39 0
end_mutex_group
begin_mutex_group
bw
2
1 5
41 0
end_mutex_group
begin_mutex_group
bw
2
1 5
43 0
end_mutex_group
begin_mutex_group
bw
2
1 5
45 0
end_mutex_group
begin_mutex_group
bw
2
1 5
47 0
end_mutex_group
begin_mutex_group
bw
2
1 5
49 0
end_mutex_group
begin_mutex_group
bw
2
1 5
51 0
end_mutex_group
begin_mutex_group
bw
2
1 5
53 0
end_mutex_group
begin_mutex_group
bw
2
1 5
55 0
end_mutex_group
begin_mutex_group
bw
2
1 5
57 0
end_mutex_group
begin_mutex_group
bw
2
1 5
59 0
end_mutex_group
begin_mutex_group
bw
2
1 5
61 0
end_mutex_group
begin_mutex_group
bw
2
1 5
63 0
end_mutex_group
begin_mutex_group
bw
2
1 5
65 0
end_mutex_group
begin_mutex_group
bw
2
1 5
67 0
end_mutex_group
begin_mutex_group
bw
2
1 5
69 0
end_mutex_group
begin_mutex_group
bw
2
1 5
71 0
end_mutex_group
begin_mutex_group
bw
2
1 5
73 0
end_mutex_group
begin_mutex_group
bw
2
1 5
75 0
end_mutex_group
begin_mutex_group
bw
2
1 5
77 0
end_mutex_group
begin_mutex_group
bw
2
1 5
79 0
end_mutex_group
begin_mutex_group
bw
2
1 5
81 0
end_mutex_group
begin_mutex_group
bw
2
1 5
83 0
end_mutex_group
begin_mutex_group
bw
2
1 5
85 0
end_mutex_group
begin_mutex_group
bw
2
1 5
87 0
end_mutex_group
begin_mutex_group
bw
2
1 5
89 0
end_mutex_group
begin_mutex_group
bw
2
1 5
91 0
end_mutex_group
begin_mutex_group
bw
2
1 5
93 0
end_mutex_group
begin_mutex_group
bw
2
1 5
95 0
end_mutex_group
begin_mutex_group
bw
2
1 5
97 0
end_mutex_group
begin_mutex_group
bw
2
1 5
99 0
end_mutex_group
begin_mutex_group
bw
2
1 5
101 0
end_mutex_group
begin_mutex_group
bw
2
1 5
103 0
end_mutex_group
begin_mutex_group
bw
2
1 5
105 0
end_mutex_group
begin_mutex_group
bw
2
1 5
107 0
end_mutex_group
begin_mutex_group
bw
2
1 5
109 0
end_mutex_group
begin_mutex_group
bw
2
1 5
111 0
end_mutex_group
begin_mutex_group
bw
2
1 5
113 0
end_mutex_group
begin_mutex_group
bw
2
1 5
115 0
end_mutex_group
begin_mutex_group
bw
2
1 5
117 0
end_mutex_group
begin_mutex_group
bw
2
1 5
119 0
end_mutex_group
begin_mutex_group
bw
2
1 5
121 0
end_mutex_group
begin_mutex_group
bw
2
1 5
123 0
end_mutex_group
begin_mutex_group
bw
2
1 5
125 0
end_mutex_group
begin_mutex_group
bw
2
1 5
127 0
end_mutex_group
begin_mutex_group
bw
2
1 5
129 0
end_mutex_group
begin_mutex_group
bw
2
1 5
131 0
end_mutex_group
begin_mutex_group
bw
2
1 5
133 0
end_mutex_group
begin_mutex_group
bw
2
1 5
135 0
end_mutex_group
begin_mutex_group
bw
2
1 5
137 0
end_mutex_group
begin_mutex_group
bw
2
1 5
139 0
end_mutex_group
begin_mutex_group
bw
2
1 5
141 0
end_mutex_group
begin_mutex_group
bw
2
1 5
143 0
end_mutex_group
begin_mutex_group
bw
2
1 5
145 0
end_mutex_group
begin_mutex_group
bw
2
1 5
147 0
end_mutex_group
begin_mutex_group
bw
2
1 5
149 0
end_mutex_group
begin_mutex_group
bw
2
1 6
3 0
end_mutex_group
begin_mutex_group
bw
2
1 6
5 0
end_mutex_group
begin_mutex_group
bw
2
1 6
7 0
end_mutex_group
begin_mutex_group
bw
2
1 6
9 0
end_mutex_group
begin_mutex_group
bw
2
1 6
11 0
end_mutex_group
begin_mutex_group
bw
2
1 6
13 0
end_mutex_group
begin_mutex_group
bw
2
1 6
15 0
end_mutex_group
begin_mutex_group
bw
2
1 6
17 0
end_mutex_group
begin_mutex_group
bw
2
1 6
19 0
end_mutex_group
begin_mutex_group
bw
2
1 6
21 0
end_mutex_group
begin_mutex_group
bw
2
1 6
23 0
end_mutex_group
begin_mutex_group
bw
2
1 6
25 0
end_mutex_group
begin_mutex_group
bw
2
1 6
27 0
end_mutex_group
begin_mutex_group
bw
2
1 6
29 0
end_mutex_group
begin_mutex_group
bw
2
1 6
31 0
end_mutex_group
begin_mutex_group
bw
2
1 6
33 0
end_mutex_group
begin_mutex_group
bw
2
1 6
35 0
end_mutex_group
begin_mutex_group
bw
2
1 6
37 0
end_mutex_group
begin_mutex_group
bw
2
1 6
39 0
end_mutex_group
begin_mutex_group
bw
2
1 6
41 0
end_mutex_group
begin_mutex_group
bw
2
1 6
43 0
end_mutex_group
begin_mutex_group
bw
2
1 6
45 0
end_mutex_group
begin_mutex_group
bw
2
1 6
47 0
end_mutex_group
begin_mutex_group
bw
2
1 6
49 0
end_mutex_group
begin_mutex_group
bw
2
1 6
51 0
end_mutex_group
begin_mutex_group
bw
2
1 6
53 0
end_mutex_group
begin_mutex_group
bw
2
1 6
55 0
end_mutex_group
begin_mutex_group
bw
2
1 6
57 0
end_mutex_group
begin_mutex_group
bw
2
1 6
59 0
end_mutex_group
begin_mutex_group
bw
2
1 6
61 0
end_mutex_group
begin_mutex_group
bw
2
1 6
63 0
end_mutex_group
begin_mutex_group
bw
2
1 6
65 0
end_mutex_group
begin_mutex_group
bw
2
1 6
67 0
end_mutex_group
begin_mutex_group
bw
2
1 6
69 0
end_mutex_group
begin_mutex_group
bw
2
1 6
71 0
end_mutex_group
begin_mutex_group
bw
2
1 6
73 0
end_mutex_group
begin_mutex_group
bw
2
1 6
75 0
end_mutex_group
begin_mutex_group
bw
2
1 6
77 0
end_mutex_group
begin_mutex_group
bw
2
1 6
79 0
end_mutex_group
begin_mutex_group
bw
2
1 6
81 0
end_mutex_group
begin_mutex_group
bw
2
1 6
83 0
end_mutex_group
begin_mutex_group
bw
2
1 6
85 0
end_mutex_group
begin_mutex_group
bw
2
1 6
87 0
end_mutex_group
begin_mutex_group
bw
2
1 6
89 0
end_mutex_group
begin_mutex_group
bw
2
1 6
91 0
end_mutex_group
begin_mutex_group
bw
2
1 6
93 0
end_mutex_group
begin_mutex_group
bw
2
1 6
95 0
end_mutex_group
begin_mutex_group
bw
2
1 6
97 0
end_mutex_group
begin_mutex_group
bw
2
1 6
99 0
end_mutex_group
begin_mutex_group
bw
2
1 6
101 0
end_mutex_group
begin_mutex_group
bw
2
1 6
103 0
end_mutex_group
begin_mutex_group
bw
2
1 6
105 0
end_mutex_group
begin_mutex_group
bw
2
1 6
107 0
end_mutex_group
begin_mutex_group
bw
2
1 6
109 0
end_mutex_group
begin_mutex_group
bw
2
1 6
111 0
end_mutex_group
begin_mutex_group
bw
2
1 6
113 0
end_mutex_group
begin_mutex_group
bw
2
1 6
115 0
end_mutex_group
begin_mutex_group
bw
2
1 6
117 0
end_mutex_group
begin_mutex_group
bw
2
1 6
119 0
end_mutex_group
begin_mutex_group
bw
2
1 6
121 0
end_mutex_group
begin_mutex_group
bw
2
1 6
123 0
end_mutex_group
begin_mutex_group
bw
2
1 6
125 0
end_mutex_group
begin_mutex_group
bw
2
1 6
127 0
end_mutex_group
begin_mutex_group
bw
2
1 6
129 0
end_mutex_group
begin_mutex_group
bw
2
1 6
131 0
end_mutex_group
begin_mutex_group
bw
2
1 6
133 0
end_mutex_group
begin_mutex_group
bw
2
1 6
135 0
end_mutex_group
begin_mutex_group
bw
2
1 6
137 0
end_mutex_group
begin_mutex_group
bw
2
1 6
139 0
end_mutex_group
begin_mutex_group
bw
2
1 6
141 0
end_mutex_group
begin_mutex_group
bw
2
1 6
143 0
end_mutex_group
begin_mutex_group
bw
2
1 6
145 0
end_mutex_group
begin_mutex_group
bw
2
1 6
147 0
end_mutex_group
begin_mutex_group
bw
2
1 6
149 0
end_mutex_group
begin_mutex_group
bw
2
1 7
3 0
end_mutex_group
begin_mutex_group
bw
2
1 7
5 0
end_mutex_group
begin_mutex_group
bw
2
1 7
7 0
end_mutex_group
begin_mutex_group
bw
2
1 7
9 0
end_mutex_group
begin_mutex_group
bw
2
1 7
11 0
end_mutex_group
begin_mutex_group
bw
2
1 7
13 0
end_mutex_group
begin_mutex_group
bw
2
1 7
15 0
end_mutex_group
begin_mutex_group
bw
2
1 7
17 0
end_mutex_group
begin_mutex_group
bw
2
1 7
19 0
end_mutex_group
begin_mutex_group
bw
2
1 7
21 0
end_mutex_group
begin_mutex_group
bw
2
1 7
23 0
end_mutex_group
begin_mutex_group
bw
2
1 7
25 0
end_mutex_group
begin_mutex_group
bw
2
1 7
27 0
end_mutex_group
begin_mutex_group
bw
2
1 7
29 0
end_mutex_group
begin_mutex_group
bw
2
1 7
31 0
end_mutex_group
begin_mutex_group
bw
2
1 7
33 0
end_mutex_group
begin_mutex_group
bw
2
1 7
35 0
end_mutex_group
begin_mutex_group
bw
2
1 7
37 0
end_mutex_group
begin_mutex_group
bw
2
1 7
39 0
end_mutex_group
begin_mutex_group
bw
2
1 7
41 0
end_mutex_group
begin_mutex_group
bw
2
1 7
43 0
end_mutex_group
begin_mutex_group
bw
2
1 7
45 0
end_mutex_group
begin_mutex_group
bw
2
1 7
47 0
end_mutex_group
begin_mutex_group
bw
2
1 7
49 0
end_mutex_group
begin_mutex_group
bw
2
1 7
51 0
end_mutex_group
begin_mutex_group
bw
2
1 7
53 0
end_mutex_group
begin_mutex_group
bw
2
1 7
55 0
end_mutex_group
begin_mutex_group
bw
2
1 7
57 0
end_mutex_group
begin_mutex_group
bw
2
1 7
59 0
end_mutex_group
begin_mutex_group
bw
2
1 7
61 0
end_mutex_group
begin_mutex_group
bw
2
1 7
63 0
end_mutex_group
begin_mutex_group
bw
2
1 7
65 0
end_mutex_group
begin_mutex_group
bw
2
1 7
67 0
end_mutex_group
begin_mutex_group
bw
2
1 7
69 0
end_mutex_group
begin_mutex_group
bw
2
1 7
71 0
end_mutex_group
begin_mutex_group
bw
2
1 7
73 0
end_mutex_group
begin_mutex_group
bw
2
1 7
75 0
end_mutex_group
begin_mutex_group
bw
2
1 7
77 0
end_mutex_group
begin_mutex_group
bw
2
1 7
79 0
end_mutex_group
begin_mutex_group
bw
2
1 7
81 0
end_mutex_group
begin_mutex_group
bw
2
1 7
83 0
end_mutex_group
begin_mutex_group
bw
2
1 7
85 0
end_mutex_group
begin_mutex_group
bw
2
1 7
87 0
end_mutex_group
begin_mutex_group
bw
2
1 7
89 0
end_mutex_group
begin_mutex_group
bw
2
1 7
91 0
end_mutex_group
begin_mutex_group
bw
2
1 7
93 0
end_mutex_group
begin_mutex_group
bw
2
1 7
95 0
end_mutex_group
begin_mutex_group
bw
2
1 7
97 0
end_mutex_group
begin_mutex_group
bw
2
1 7
99 0
end_mutex_group
begin_mutex_group
bw
2
1 7
101 0
end_mutex_group
begin_mutex_group
bw
2
1 7
103 0
end_mutex_group
begin_mutex_group
bw
2
1 7
105 0
end_mutex_group
begin_mutex_group
bw
2
1 7
107 0
end_mutex_group
begin_mutex_group
bw
2
1 7
109 0
end_mutex_group
begin_mutex_group
bw
2
1 7
111 0
end_mutex_group
begin_mutex_group
bw
2
1 7
113 0
end_mutex_group
begin_mutex_group
bw
2
1 7
115 0
end_mutex_group
begin_mutex_group
bw
2
1 7
117 0
end_mutex_group
begin_mutex_group
bw
2
1 7
119 0
end_mutex_group
begin_mutex_group
bw
2
1 7
121 0
end_mutex_group
begin_mutex_group
bw
2
1 7
123 0
end_mutex_group
begin_mutex_group
bw
2
1 7
125 0
end_mutex_group
begin_mutex_group
bw
2
1 7
127 0
end_mutex_group
begin_mutex_group
bw
2
1 7
129 0
end_mutex_group
begin_mutex_group
bw
2
1 7
131 0
end_mutex_group
begin_mutex_group
bw
2
1 7
133 0
end_mutex_group
begin_mutex_group
bw
2
1 7
135 0
end_mutex_group
begin_mutex_group
bw
2
1 7
137 0
end_mutex_group
begin_mutex_group
bw
2
1 7
139 0
end_mutex_group
begin_mutex_group
bw
2
1 7
141 0
end_mutex_group
begin_mutex_group
bw
2
1 7
143 0
end_mutex_group
begin_mutex_group
bw
2
1 7
145 0
end_mutex_group
begin_mutex_group
bw
2
1 7
147 0
end_mutex_group
begin_mutex_group
bw
2
1 7
149 0
end_mutex_group
begin_mutex_group
bw
2
1 8
3 0
end_mutex_group
begin_mutex_group
bw
2
1 8
5 0
end_mutex_group
begin_mutex_group
bw
2
1 8
7 0
end_mutex_group
begin_mutex_group
bw
2
1 8
9 0
end_mutex_group
begin_mutex_group
bw
2
1 8
11 0
end_mutex_group
begin_mutex_group
bw
2
1 8
13 0
end_mutex_group
begin_mutex_group
bw
2
1 8
15 0
end_mutex_group
begin_mutex_group
bw
2
1 8
17 0
end_mutex_group
begin_mutex_group
bw
2
1 8
19 0
end_mutex_group
begin_mutex_group
bw
2
1 8
21 0
end_mutex_group
begin_mutex_group
bw
2
1 8
23 0
end_mutex_group
begin_mutex_group
bw
2
1 8
25 0
end_mutex_group
begin_mutex_group
bw
2
1 8
27 0
end_mutex_group
begin_mutex_group
bw
2
1 8
29 0
end_mutex_group
begin_mutex_group
bw
2
1 8
31 0
end_mutex_group
begin_mutex_group
bw
2
1 8
33 0
end_mutex_group
begin_mutex_group
bw
2
1 8
35 0
end_mutex_group
begin_mutex_group
bw
2
1 8
37 0
end_mutex_group
begin_mutex_group
bw
2
1 8
39 0
end_mutex_group
begin_mutex_group
bw
2
1 8
41 0
end_mutex_group
begin_mutex_group
bw
2
1 8
43 0
end_mutex_group
begin_mutex_group
bw
2
1 8
45 0
end_mutex_group
begin_mutex_group
bw
2
1 8
47 0
end_mutex_group
begin_mutex_group
bw
2
1 8
49 0
end_mutex_group
begin_mutex_group
bw
2
1 8
51 0
end_mutex_group
begin_mutex_group
bw
2
1 8
53 0
end_mutex_group
begin_mutex_group
bw
2
1 8
55 0
end_mutex_group
begin_mutex_group
bw
2
1 8
57 0
end_mutex_group
begin_mutex_group
bw
2
1 8
59 0
end_mutex_group
begin_mutex_group
bw
2
1 8
61 0
end_mutex_group
begin_mutex_group
bw
2
1 8
63 0
end_mutex_group
begin_mutex_group
bw
2
1 8
65 0
end_mutex_group
begin_mutex_group
bw
2
1 8
67 0
end_mutex_group
begin_mutex_group
bw
2
1 8
69 0
end_mutex_group
begin_mutex_group
bw
2
1 8
71 0
end_mutex_group
begin_mutex_group
bw
2
1 8
73 0
end_mutex_group
begin_mutex_group
bw
2
1 8
75 0
end_mutex_group
begin_mutex_group
bw
2
1 8
77 0
end_mutex_group
begin_mutex_group
bw
2
1 8
79 0
end_mutex_group
begin_mutex_group
bw
2
1 8
81 0
end_mutex_group
begin_mutex_group
bw
2
1 8
83 0
end_mutex_group
begin_mutex_group
bw
2
1 8
85 0
end_mutex_group
begin_mutex_group
bw
2
1 8
87 0
end_mutex_group
begin_mutex_group
bw
2
1 8
89 0
end_mutex_group
begin_mutex_group
bw
2
1 8
91 0
end_mutex_group
begin_mutex_group
bw
2
1 8
93 0
end_mutex_group
begin_mutex_group
bw
2
1 8
95 0
end_mutex_group
begin_mutex_group
bw
2
1 8
97 0
end_mutex_group
begin_mutex_group
bw
2
1 8
99 0
end_mutex_group
begin_mutex_group
bw
2
1 8
101 0
end_mutex_group
begin_mutex_group
bw
2
1 8
103 0
end_mutex_group
begin_mutex_group
bw
2
1 8
105 0
end_mutex_group
begin_mutex_group
bw
2
1 8
107 0
end_mutex_group
begin_mutex_group
bw
2
1 8
109 0
end_mutex_group
begin_mutex_group
bw
2
1 8
111 0
end_mutex_group
begin_mutex_group
bw
2
1 8
113 0
end_mutex_group
begin_mutex_group
bw
2
1 8
115 0
end_mutex_group
begin_mutex_group
bw
2
1 8
117 0
end_mutex_group
begin_mutex_group
bw
2
1 8
119 0
end_mutex_group
begin_mutex_group
bw
2
1 8
121 0
end_mutex_group
begin_mutex_group
bw
2
1 8
123 0
end_mutex_group
begin_mutex_group
bw
2
1 8
125 0
end_mutex_group
begin_mutex_group
bw
2
1 8
127 0
end_mutex_group
begin_mutex_group
bw
2
1 8
129 0
end_mutex_group
begin_mutex_group
bw
2
1 8
131 0
end_mutex_group
begin_mutex_group
bw
2
1 8
133 0
end_mutex_group
begin_mutex_group
bw
2
1 8
135 0
end_mutex_group
begin_mutex_group
bw
2
1 8
137 0
end_mutex_group
begin_mutex_group
bw
2
1 8
139 0
end_mutex_group
begin_mutex_group
bw
2
1 8
141 0
end_mutex_group
begin_mutex_group
bw
2
1 8
143 0
end_mutex_group
begin_mutex_group
bw
2
1 8
145 0
end_mutex_group
begin_mutex_group
bw
2
1 8
147 0
end_mutex_group
begin_mutex_group
bw
2
1 8
149 0
end_mutex_group
begin_mutex_group
bw
2
1 9
3 0
end_mutex_group
begin_mutex_group
bw
2
1 9
5 0
end_mutex_group
begin_mutex_group
bw
2
1 9
7 0
end_mutex_group
begin_mutex_group
bw
2
1 9
9 0
end_mutex_group
begin_mutex_group
bw
2
1 9
11 0
end_mutex_group
begin_mutex_group
bw
2
1 9
13 0
end_mutex_group
begin_mutex_group
bw
2
1 9
15 0
end_mutex_group
begin_mutex_group
bw
2
1 9
17 0
end_mutex_group
begin_mutex_group
bw
2
1 9
19 0
end_mutex_group
begin_mutex_group
bw
2
1 9
21 0
end_mutex_group
begin_mutex_group
bw
2
1 9
23 0
end_mutex_group
begin_mutex_group
bw
2
1 9
25 0
end_mutex_group
begin_mutex_group
bw
2
1 9
27 0
end_mutex_group
begin_mutex_group
bw
2
1 9
29 0
end_mutex_group
begin_mutex_group
bw
2
1 9
31 0
end_mutex_group
begin_mutex_group
bw
2
1 9
33 0
end_mutex_group
begin_mutex_group
bw
2
1 9
35 0
end_mutex_group
begin_mutex_group
bw
2
1 9
37 0
end_mutex_group
begin_mutex_group
bw
2
1 9
39 0
end_mutex_group
begin_mutex_group
bw
2
1 9
41 0
end_mutex_group
begin_mutex_group
bw
2
1 9
43 0
end_mutex_group
begin_mutex_group
bw
2
1 9
45 0
end_mutex_group
begin_mutex_group
bw
2
1 9
47 0
end_mutex_group
begin_mutex_group
bw
2
1 9
49 0
end_mutex_group
begin_mutex_group
bw
2
1 9
51 0
end_mutex_group
begin_mutex_group
bw
2
1 9
53 0
end_mutex_group
begin_mutex_group
bw
2
1 9
55 0
end_mutex_group
begin_mutex_group
bw
2
1 9
57 0
end_mutex_group
begin_mutex_group
bw
2
1 9
59 0
end_mutex_group
begin_mutex_group
bw
2
1 9
61 0
end_mutex_group
begin_mutex_group
bw
2
1 9
63 0
end_mutex_group
begin_mutex_group
bw
2
1 9
65 0
end_mutex_group
begin_mutex_group
bw
2
1 9
67 0
end_mutex_group
begin_mutex_group
bw
2
1 9
69 0
end_mutex_group
begin_mutex_group
bw
2
1 9
71 0
end_mutex_group
begin_mutex_group
bw
2
1 9
73 0
end_mutex_group
begin_mutex_group
bw
2
1 9
75 0
end_mutex_group
begin_mutex_group
bw
2
1 9
77 0
end_mutex_group
begin_mutex_group
bw
2
1 9
79 0
end_mutex_group
begin_mutex_group
bw
2
1 9
81 0
end_mutex_group
begin_mutex_group
bw
2
1 9
83 0
end_mutex_group
begin_mutex_group
bw
2
1 9
85 0
end_mutex_group
begin_mutex_group
bw
2
1 9
87 0
end_mutex_group
begin_mutex_group
bw
2
1 9
89 0
end_mutex_group
begin_mutex_group
bw
2
1 9
91 0
end_mutex_group
begin_mutex_group
bw
2
1 9
93 0
end_mutex_group
begin_mutex_group
bw
2
1 9
95 0
end_mutex_group
begin_mutex_group
bw
2
1 9
97 0
end_mutex_group
begin_mutex_group
bw
2
1 9
99 0
end_mutex_group
begin_mutex_group
bw
2
1 9
101 0
end_mutex_group
begin_mutex_group
bw
2
1 9
103 0
end_mutex_group
begin_mutex_group
bw
2
1 9
105 0
end_mutex_group
begin_mutex_group
bw
2
1 9
107 0
end_mutex_group
begin_mutex_group
bw
2
1 9
109 0
end_mutex_group
begin_mutex_group
bw
2
1 9
111 0
end_mutex_group
begin_mutex_group
bw
2
1 9
113 0
end_mutex_group
begin_mutex_group
bw
2
1 9
115 0
end_mutex_group
begin_mutex_group
bw
2
1 9
117 0
end_mutex_group
begin_mutex_group
bw
2
1 9
119 0
end_mutex_group
begin_mutex_group
bw
2
1 9
121 0
end_mutex_group
begin_mutex_group
bw
2
1 9
123 0
end_mutex_group
begin_mutex_group
bw
2
1 9
125 0
end_mutex_group
begin_mutex_group
bw
2
1 9
127 0
end_mutex_group
begin_mutex_group
bw
2
1 9
129 0
end_mutex_group
begin_mutex_group
bw
2
1 9
131 0
end_mutex_group
begin_mutex_group
bw
2
1 9
133 0
end_mutex_group
begin_mutex_group
bw
2
1 9
135 0
end_mutex_group
begin_mutex_group
bw
2
1 9
137 0
end_mutex_group
begin_mutex_group
bw
2
1 9
139 0
end_mutex_group
begin_mutex_group
bw
2
1 9
141 0
end_mutex_group
begin_mutex_group
bw
2
1 9
143 0
end_mutex_group
begin_mutex_group
bw
2
1 9
145 0
end_mutex_group
begin_mutex_group
bw
2
1 9
147 0
end_mutex_group
begin_mutex_group
bw
2
1 9
149 0
end_mutex_group
begin_mutex_group
bw
2
1 10
3 0
end_mutex_group
begin_mutex_group
bw
2
1 10
5 0
end_mutex_group
begin_mutex_group
bw
2
1 10
7 0
end_mutex_group
begin_mutex_group
bw
2
1 10
9 0
end_mutex_group
begin_mutex_group
bw
2
1 10
11 0
end_mutex_group
begin_mutex_group
bw
2
1 10
13 0
end_mutex_group
begin_mutex_group
bw
2
1 10
15 0
end_mutex_group
begin_mutex_group
bw
2
1 10
17 0
end_mutex_group
begin_mutex_group
bw
2
1 10
19 0
end_mutex_group
begin_mutex_group
bw
2
1 10
21 0
end_mutex_group
begin_mutex_group
bw
2
1 10
23 0
end_mutex_group
begin_mutex_group
bw
2
1 10
25 0
end_mutex_group
begin_mutex_group
bw
2
1 10
27 0
end_mutex_group
begin_mutex_group
bw
2
1 10
29 0
end_mutex_group
begin_mutex_group
bw
2
1 10
31 0
end_mutex_group
begin_mutex_group
bw
2
1 10
33 0
end_mutex_group
begin_mutex_group
bw
2
1 10
35 0
end_mutex_group
begin_mutex_group
bw
2
1 10
37 0
end_mutex_group
begin_mutex_group
bw
2
1 10
39 0
end_mutex_group
begin_mutex_group
bw
2
1 10
41 0
end_mutex_group
begin_mutex_group
bw
2
1 10
43 0
end_mutex_group
begin_mutex_group
bw
2
1 10
45 0
end_mutex_group
begin_mutex_group
bw
2
1 10
47 0
end_mutex_group
begin_mutex_group
bw
2
1 10
49 0
end_mutex_group
begin_mutex_group
bw
2
1 10
51 0
end_mutex_group
begin_mutex_group
bw
2
1 10
53 0
end_mutex_group
begin_mutex_group
bw
2
1 10
55 0
end_mutex_group
begin_mutex_group
bw
2
1 10
57 0
end_mutex_group
begin_mutex_group
bw
2
1 10
59 0
end_mutex_group
begin_mutex_group
bw
2
1 10
61 0
end_mutex_group
begin_mutex_group
bw
2
1 10
63 0
end_mutex_group
begin_mutex_group
bw
2
1 10
65 0
end_mutex_group
begin_mutex_group
bw
2
1 10
67 0
end_mutex_group
begin_mutex_group
bw
2
1 10
69 0
end_mutex_group
begin_mutex_group
bw
2
1 10
71 0
end_mutex_group
begin_mutex_group
bw
2
1 10
73 0
end_mutex_group
begin_mutex_group
bw
2
1 10
75 0
end_mutex_group
begin_mutex_group
bw
2
1 10
77 0
end_mutex_group
begin_mutex_group
bw
2
1 10
79 0
end_mutex_group
begin_mutex_group
bw
2
1 10
81 0
end_mutex_group
begin_mutex_group
bw
2
1 10
83 0
end_mutex_group
begin_mutex_group
bw
2
1 10
85 0
end_mutex_group
begin_mutex_group
bw
2
1 10
87 0
end_mutex_group
begin_mutex_group
bw
2
1 10
89 0
end_mutex_group
begin_mutex_group
bw
2
1 10
91 0
end_mutex_group
begin_mutex_group
bw
2
1 10
93 0
end_mutex_group
begin_mutex_group
bw
2
1 10
95 0
end_mutex_group
begin_mutex_group
bw
2
1 10
97 0
end_mutex_group
begin_mutex_group
bw
2
1 10
99 0
end_mutex_group
begin_mutex_group
bw
2
1 10
101 0
end_mutex_group
begin_mutex_group
bw
2
1 10
103 0
end_mutex_group
begin_mutex_group
bw
2
1 10
105 0
end_mutex_group
begin_mutex_group
bw
2
1 10
107 0
end_mutex_group
begin_mutex_group
bw
2
1 10
109 0
end_mutex_group
begin_mutex_group
bw
2
1 10
111 0
end_mutex_group
begin_mutex_group
bw
2
1 10
113 0
end_mutex_group
begin_mutex_group
bw
2
1 10
115 0
end_mutex_group
begin_mutex_group
bw
2
1 10
117 0
end_mutex_group
begin_mutex_group
bw
2
1 10
119 0
end_mutex_group
begin_mutex_group
bw
2
1 10
121 0
end_mutex_group
begin_mutex_group
bw
2
1 10
123 0
end_mutex_group
begin_mutex_group
bw
2
1 10
125 0
end_mutex_group
begin_mutex_group
bw
2
1 10
127 0
end_mutex_group
begin_mutex_group
bw
2
1 10
129 0
end_mutex_group
begin_mutex_group
bw
2
1 10
131 0
end_mutex_group
begin_mutex_group
bw
2
1 10
133 0
end_mutex_group
begin_mutex_group
bw
2
1 10
135 0
end_mutex_group
begin_mutex_group
bw
2
1 10
137 0
end_mutex_group
begin_mutex_group
bw
2
1 10
139 0
end_mutex_group
begin_mutex_group
bw
2
1 10
141 0
end_mutex_group
begin_mutex_group
bw
2
1 10
143 0
end_mutex_group
begin_mutex_group
bw
2
1 10
145 0
end_mutex_group
begin_mutex_group
bw
2
1 10
147 0
end_mutex_group
begin_mutex_group
bw
2
1 10
149 0
end_mutex_group
begin_mutex_group
bw
2
1 11
3 0
end_mutex_group
begin_mutex_group
bw
2
1 11
5 0
end_mutex_group
begin_mutex_group
bw
2
1 11
7 0
end_mutex_group
begin_mutex_group
bw
2
1 11
9 0
end_mutex_group
begin_mutex_group
bw
2
1 11
11 0
end_mutex_group
begin_mutex_group
bw
2
1 11
13 0
end_mutex_group
begin_mutex_group
bw
2
1 11
15 0
end_mutex_group
begin_mutex_group
bw
2
1 11
17 0
end_mutex_group
begin_mutex_group
bw
2
1 11
19 0
end_mutex_group
begin_mutex_group
bw
2
1 11
21 0
end_mutex_group
begin_mutex_group
bw
2
1 11
23 0
end_mutex_group
begin_mutex_group
bw
2
1 11
25 0
end_mutex_group
begin_mutex_group
bw
2
1 11
27 0
end_mutex_group
begin_mutex_group
bw
2
1 11
29 0
end_mutex_group
begin_mutex_group
bw
2
1 11
31 0
end_mutex_group
begin_mutex_group
bw
2
1 11
33 0
end_mutex_group
begin_mutex_group
bw
2
1 11
35 0
end_mutex_group
begin_mutex_group
bw
2
1 11
37 0
end_mutex_group
begin_mutex_group
bw
2
1 11
39 0
end_mutex_group
begin_mutex_group
bw
2
1 11
41 0
end_mutex_group
begin_mutex_group
bw
2
1 11
43 0
end_mutex_group
begin_mutex_group
bw
2
1 11
45 0
end_mutex_group
begin_mutex_group
bw
2
1 11
47 0
end_mutex_group
begin_mutex_group
bw
2
1 11
49 0
end_mutex_group
begin_mutex_group
bw
2
1 11
51 0
end_mutex_group
begin_mutex_group
bw
2
1 11
53 0
end_mutex_group
begin_mutex_group
bw
2
1 11
55 0
end_mutex_group
begin_mutex_group
bw
2
1 11
57 0
end_mutex_group
begin_mutex_group
bw
2
1 11
59 0
end_mutex_group
begin_mutex_group
bw
2
1 11
61 0
end_mutex_group
begin_mutex_group
bw
2
1 11
63 0
end_mutex_group
begin_mutex_group
bw
2
1 11
65 0
end_mutex_group
begin_mutex_group
bw
2
1 11
67 0
end_mutex_group
begin_mutex_group
bw
2
1 11
69 0
end_mutex_group
begin_mutex_group
bw
2
1 11
71 0
end_mutex_group
begin_mutex_group
bw
2
1 11
73 0
end_mutex_group
begin_mutex_group
bw
2
1 11
75 0
end_mutex_group
begin_mutex_group
bw
2
1 11
77 0
end_mutex_group
begin_mutex_group
bw
2
1 11
79 0
end_mutex_group
begin_mutex_group
bw
2
1 11
81 0
end_mutex_group
begin_mutex_group
bw
2
1 11
83 0
end_mutex_group
begin_mutex_group
bw
2
1 11
85 0
end_mutex_group
begin_mutex_group
bw
2
1 11
87 0
end_mutex_group
begin_mutex_group
bw
2
1 11
89 0
end_mutex_group
begin_mutex_group
bw
2
1 11
91 0
end_mutex_group
begin_mutex_group
bw
2
1 11
93 0
end_mutex_group
begin_mutex_group
bw
2
1 11
95 0
end_mutex_group
begin_mutex_group
bw
2
1 11
97 0
end_mutex_group
begin_mutex_group
bw
2
1 11
99 0
end_mutex_group
begin_mutex_group
bw
2
1 11
101 0
end_mutex_group
begin_mutex_group
bw
2
1 11
103 0
end_mutex_group
begin_mutex_group
bw
2
1 11
105 0
end_mutex_group
begin_mutex_group
bw
2
1 11
107 0
end_mutex_group
begin_mutex_group
bw
2
1 11
109 0
end_mutex_group
begin_mutex_group
bw
2
1 11
111 0
end_mutex_group
begin_mutex_group
bw
2
1 11
113 0
end_mutex_group
begin_mutex_group
bw
2
1 11
115 0
end_mutex_group
begin_mutex_group
bw
2
1 11
117 0
end_mutex_group
begin_mutex_group
bw
2
1 11
119 0
end_mutex_group
begin_mutex_group
bw
2
1 11
121 0
end_mutex_group
begin_mutex_group
bw
2
1 11
123 0
end_mutex_group
begin_mutex_group
bw
2
1 11
125 0
end_mutex_group
begin_mutex_group
bw
2
1 11
127 0
end_mutex_group
begin_mutex_group
bw
2
1 11
129 0
end_mutex_group
begin_mutex_group
bw
2
1 11
131 0
end_mutex_group
begin_mutex_group
bw
2
1 11
133 0
end_mutex_group
begin_mutex_group
bw
2
1 11
135 0
end_mutex_group
begin_mutex_group
bw
2
1 11
137 0
end_mutex_group
begin_mutex_group
bw
2
1 11
139 0
end_mutex_group
begin_mutex_group
bw
2
1 11
141 0
end_mutex_group
begin_mutex_group
bw
2
1 11
143 0
end_mutex_group
begin_mutex_group
bw
2
1 11
145 0
end_mutex_group
begin_mutex_group
bw
2
1 11
147 0
end_mutex_group
begin_mutex_group
bw
2
1 11
149 0
end_mutex_group
begin_mutex_group
bw
2
1 12
3 0
end_mutex_group
begin_mutex_group
bw
2
1 12
5 0
end_mutex_group
begin_mutex_group
bw
2
1 12
7 0
end_mutex_group
begin_mutex_group
bw
2
1 12
9 0
end_mutex_group
begin_mutex_group
bw
2
1 12
11 0
end_mutex_group
begin_mutex_group
bw
2
1 12
13 0
end_mutex_group
begin_mutex_group
bw
2
1 12
15 0
end_mutex_group
begin_mutex_group
bw
2
1 12
17 0
end_mutex_group
begin_mutex_group
bw
2
1 12
19 0
end_mutex_group
begin_mutex_group
bw
2
1 12
21 0
end_mutex_group
begin_mutex_group
bw
2
1 12
23 0
end_mutex_group
begin_mutex_group
bw
2
1 12
25 0
end_mutex_group
begin_mutex_group
bw
2
1 12
27 0
end_mutex_group
begin_mutex_group
bw
2
1 12
29 0
end_mutex_group
begin_mutex_group
bw
2
1 12
31 0
end_mutex_group
begin_mutex_group
bw
2
1 12
33 0
end_mutex_group
begin_mutex_group
bw
2
1 12
35 0
end_mutex_group
begin_mutex_group
bw
2
1 12
37 0
end_mutex_group
begin_mutex_group
bw
2
1 12
39 0
end_mutex_group
begin_mutex_group
bw
2
1 12
41 0
end_mutex_group
begin_mutex_group
bw
2
1 12
43 0
end_mutex_group
begin_mutex_group
bw
2
1 12
45 0
end_mutex_group
begin_mutex_group
bw
2
1 12
47 0
end_mutex_group
begin_mutex_group
bw
2
1 12
49 0
end_mutex_group
begin_mutex_group
bw
2
1 12
51 0
end_mutex_group
begin_mutex_group
bw
2
1 12
53 0
end_mutex_group
begin_mutex_group
bw
2
1 12
55 0
end_mutex_group
begin_mutex_group
bw
2
1 12
57 0
end_mutex_group
begin_mutex_group
bw
2
1 12
59 0
end_mutex_group
begin_mutex_group
bw
2
1 12
61 0
end_mutex_group
begin_mutex_group
bw
2
1 12
63 0
end_mutex_group
begin_mutex_group
bw
2
1 12
65 0
end_mutex_group
begin_mutex_group
bw
2
1 12
67 0
end_mutex_group
begin_mutex_group
bw
2
1 12
69 0
end_mutex_group
begin_mutex_group
bw
2
1 12
71 0
end_mutex_group
begin_mutex_group
bw
2
1 12
73 0
end_mutex_group
begin_mutex_group
bw
2
1 12
75 0
end_mutex_group
begin_mutex_group
bw
2
1 12
77 0
end_mutex_group
begin_mutex_group
bw
2
1 12
79 0
end_mutex_group
begin_mutex_group
bw
2
1 12
81 0
end_mutex_group
begin_mutex_group
bw
2
1 12
83 0
end_mutex_group
begin_mutex_group
bw
2
1 12
85 0
end_mutex_group
begin_mutex_group
bw
2
1 12
87 0
end_mutex_group
begin_mutex_group
bw
2
1 12
89 0
end_mutex_group
begin_mutex_group
bw
2
1 12
91 0
end_mutex_group
begin_mutex_group
bw
2
1 12
93 0
end_mutex_group
begin_mutex_group
bw
2
1 12
95 0
end_mutex_group
begin_mutex_group
bw
2
1 12
97 0
end_mutex_group
begin_mutex_group
bw
2
1 12
99 0
end_mutex_group
begin_mutex_group
bw
2
1 12
101 0
end_mutex_group
begin_mutex_group
bw
2
1 12
103 0
end_mutex_group
begin_mutex_group
bw
2
1 12
105 0
end_mutex_group
begin_mutex_group
bw
2
1 12
107 0
end_mutex_group
begin_mutex_group
bw
2
1 12
109 0
end_mutex_group
begin_mutex_group
bw
2
1 12
111 0
end_mutex_group
begin_mutex_group
bw
2
1 12
113 0
end_mutex_group
begin_mutex_group
bw
2
1 12
115 0
end_mutex_group
begin_mutex_group
bw
2
1 12
117 0
end_mutex_group
begin_mutex_group
bw
2
1 12
119 0
end_mutex_group
begin_mutex_group
bw
2
1 12
121 0
end_mutex_group
begin_mutex_group
bw
2
1 12
123 0
end_mutex_group
begin_mutex_group
bw
2
1 12
125 0
end_mutex_group
begin_mutex_group
bw
2
1 12
127 0
end_mutex_group
begin_mutex_group
bw
2
1 12
129 0
end_mutex_group
begin_mutex_group
bw
2
1 12
131 0
end_mutex_group
begin_mutex_group
bw
2
1 12
133 0
end_mutex_group
begin_mutex_group
bw
2
1 12
135 0
end_mutex_group
begin_mutex_group
bw
2
1 12
137 0
end_mutex_group
begin_mutex_group
bw
2
1 12
139 0
end_mutex_group
begin_mutex_group
bw
2
1 12
141 0
end_mutex_group
begin_mutex_group
bw
2
1 12
143 0
end_mutex_group
begin_mutex_group
bw
2
1 12
145 0
end_mutex_group
begin_mutex_group
bw
2
1 12
147 0
end_mutex_group
begin_mutex_group
bw
2
1 12
149 0
end_mutex_group
begin_mutex_group
bw
2
1 13
3 0
end_mutex_group
begin_mutex_group
bw
2
1 13
5 0
end_mutex_group
begin_mutex_group
bw
2
1 13
7 0
end_mutex_group
begin_mutex_group
bw
2
1 13
9 0
end_mutex_group
begin_mutex_group
bw
2
1 13
11 0
end_mutex_group
begin_mutex_group
bw
2
1 13
13 0
end_mutex_group
begin_mutex_group
bw
2
1 13
15 0
end_mutex_group
begin_mutex_group
bw
2
1 13
17 0
end_mutex_group
begin_mutex_group
bw
2
1 13
19 0
end_mutex_group
begin_mutex_group
bw
2
1 13
21 0
end_mutex_group
begin_mutex_group
bw
2
1 13
23 0
end_mutex_group
begin_mutex_group
bw
2
1 13
25 0
end_mutex_group
begin_mutex_group
bw
2
1 13
27 0
end_mutex_group
begin_mutex_group
bw
2
1 13
29 0
end_mutex_group
begin_mutex_group
bw
2
1 13
31 0
end_mutex_group
begin_mutex_group
bw
2
1 13
33 0
end_mutex_group
begin_mutex_group
bw
2
1 13
35 0
end_mutex_group
begin_mutex_group
bw
2
1 13
37 0
end_mutex_group
begin_mutex_group
bw
2
1 13
39 0
end_mutex_group
begin_mutex_group
bw
2
1 13
41 0
end_mutex_group
begin_mutex_group
bw
2
1 13
43 0
end_mutex_group
begin_mutex_group
bw
2
1 13
45 0
end_mutex_group
begin_mutex_group
bw
2
1 13
47 0
end_mutex_group
begin_mutex_group
bw
2
1 13
49 0
end_mutex_group
begin_mutex_group
bw
2
1 13
51 0
end_mutex_group
begin_mutex_group
bw
2
1 13
53 0
end_mutex_group
begin_mutex_group
bw
2
1 13
55 0
end_mutex_group
begin_mutex_group
bw
2
1 13
57 0
end_mutex_group
begin_mutex_group
bw
2
1 13
59 0
end_mutex_group
begin_mutex_group
bw
2
1 13
61 0
end_mutex_group
begin_mutex_group
bw
2
1 13
63 0
end_mutex_group
begin_mutex_group
bw
2
1 13
65 0
end_mutex_group
begin_mutex_group
bw
2
1 13
67 0
end_mutex_group
begin_mutex_group
bw
2
1 13
69 0
end_mutex_group
begin_mutex_group
bw
2
1 13
71 0
end_mutex_group
begin_mutex_group
bw
2
1 13
73 0
end_mutex_group
begin_mutex_group
bw
2
1 13
75 0
end_mutex_group
begin_mutex_group
bw
2
1 13
77 0
end_mutex_group
begin_mutex_group
bw
2
1 13
79 0
end_mutex_group
begin_mutex_group
bw
2
1 13
81 0
end_mutex_group
begin_mutex_group
bw
2
1 13
83 0
end_mutex_group
begin_mutex_group
bw
2
1 13
85 0
end_mutex_group
begin_mutex_group
bw
2
1 13
87 0
end_mutex_group
begin_mutex_group
bw
2
1 13
89 0
end_mutex_group
begin_mutex_group
bw
2
1 13
91 0
end_mutex_group
begin_mutex_group
bw
2
1 13
93 0
end_mutex_group
begin_mutex_group
bw
2
1 13
95 0
end_mutex_group
begin_mutex_group
bw
2
1 13
97 0
end_mutex_group
begin_mutex_group
bw
2
1 13
99 0
end_mutex_group
begin_mutex_group
bw
2
1 13
101 0
end_mutex_group
begin_mutex_group
bw
2
1 13
103 0
end_mutex_group
begin_mutex_group
bw
2
1 13
105 0
end_mutex_group
begin_mutex_group
bw
2
1 13
107 0
end_mutex_group
begin_mutex_group
bw
2
1 13
109 0
end_mutex_group
begin_mutex_group
bw
2
1 13
111 0
end_mutex_group
begin_mutex_group
bw
2
1 13
113 0
end_mutex_group
begin_mutex_group
bw
2
1 13
115 0
end_mutex_group
begin_mutex_group
bw
2
1 13
117 0
end_mutex_group
begin_mutex_group
bw
2
1 13
119 0
end_mutex_group
begin_mutex_group
bw
2
1 13
121 0
end_mutex_group
begin_mutex_group
bw
2
1 13
123 0
end_mutex_group
begin_mutex_group
bw
2
1 13
125 0
end_mutex_group
begin_mutex_group
bw
2
1 13
127 0
end_mutex_group
begin_mutex_group
bw
2
1 13
129 0
end_mutex_group
begin_mutex_group
bw
2
1 13
131 0
end_mutex_group
begin_mutex_group
bw
2
1 13
133 0
end_mutex_group
begin_mutex_group
bw
2
1 13
135 0
end_mutex_group
begin_mutex_group
bw
2
1 13
137 0
end_mutex_group
begin_mutex_group
bw
2
1 13
139 0
end_mutex_group
begin_mutex_group
bw
2
1 13
141 0
end_mutex_group
begin_mutex_group
bw
2
1 13
143 0
end_mutex_group
begin_mutex_group
bw
2
1 13
145 0
end_mutex_group
begin_mutex_group
bw
2
1 13
147 0
end_mutex_group
begin_mutex_group
bw
2
1 13
149 0
end_mutex_group
begin_mutex_group
bw
2
1 14
3 0
end_mutex_group
begin_mutex_group
bw
2
1 14
5 0
end_mutex_group
begin_mutex_group
bw
2
1 14
7 0
end_mutex_group
begin_mutex_group
bw
2
1 14
9 0
end_mutex_group
begin_mutex_group
bw
2
1 14
11 0
end_mutex_group
begin_mutex_group
bw
2
1 14
13 0
end_mutex_group
begin_mutex_group
bw
2
1 14
15 0
end_mutex_group
begin_mutex_group
bw
2
1 14
17 0
end_mutex_group
begin_mutex_group
bw
2
1 14
19 0
end_mutex_group
begin_mutex_group
bw
2
1 14
21 0
end_mutex_group
begin_mutex_group
bw
2
1 14
23 0
end_mutex_group
begin_mutex_group
bw
2
1 14
25 0
end_mutex_group
begin_mutex_group
bw
2
1 14
27 0
end_mutex_group
begin_mutex_group
bw
2
1 14
29 0
end_mutex_group
begin_mutex_group
bw
2
1 14
31 0
end_mutex_group
begin_mutex_group
bw
2
1 14
33 0
end_mutex_group
begin_mutex_group
bw
2
1 14
35 0
end_mutex_group
begin_mutex_group
bw
2
1 14
37 0
end_mutex_group
begin_mutex_group
bw
2
1 14
39 0
end_mutex_group
begin_mutex_group
bw
2
1 14
41 0
end_mutex_group
begin_mutex_group
bw
2
1 14
43 0
end_mutex_group
begin_mutex_group
bw
2
1 14
45 0
end_mutex_group
begin_mutex_group
bw
2
1 14
47 0
end_mutex_group
begin_mutex_group
bw
2
1 14
49 0
end_mutex_group
begin_mutex_group
bw
2
1 14
51 0
end_mutex_group
begin_mutex_group
bw
2
1 14
53 0
end_mutex_group
begin_mutex_group
bw
2
1 14
55 0
end_mutex_group
begin_mutex_group
bw
2
1 14
57 0
end_mutex_group
begin_mutex_group
bw
2
1 14
59 0
end_mutex_group
begin_mutex_group
bw
2
1 14
61 0
end_mutex_group
begin_mutex_group
bw
2
1 14
63 0
end_mutex_group
begin_mutex_group
bw
2
1 14
65 0
end_mutex_group
begin_mutex_group
bw
2
1 14
67 0
end_mutex_group
begin_mutex_group
bw
2
1 14
69 0
end_mutex_group
begin_mutex_group
bw
2
1 14
71 0
end_mutex_group
begin_mutex_group
bw
2
1 14
73 0
end_mutex_group
begin_mutex_group
bw
2
1 14
75 0
end_mutex_group
begin_mutex_group
bw
2
1 14
77 0
end_mutex_group
begin_mutex_group
bw
2
1 14
79 0
end_mutex_group
begin_mutex_group
bw
2
1 14
81 0
end_mutex_group
begin_mutex_group
bw
2
1 14
83 0
end_mutex_group
begin_mutex_group
bw
2
1 14
85 0
end_mutex_group
begin_mutex_group
bw
2
1 14
87 0
end_mutex_group
begin_mutex_group
bw
2
1 14
89 0
end_mutex_group
begin_mutex_group
bw
2
1 14
91 0
end_mutex_group
begin_mutex_group
bw
2
1 14
93 0
end_mutex_group
begin_mutex_group
bw
2
1 14
95 0
end_mutex_group
begin_mutex_group
bw
2
1 14
97 0
end_mutex_group
begin_mutex_group
bw
2
1 14
99 0
end_mutex_group
begin_mutex_group
bw
2
1 14
101 0
end_mutex_group
begin_mutex_group
bw
2
1 14
103 0
end_mutex_group
begin_mutex_group
bw
2
1 14
105 0
end_mutex_group
begin_mutex_group
bw
2
1 14
107 0
end_mutex_group
begin_mutex_group
bw
2
1 14
109 0
end_mutex_group
begin_mutex_group
bw
2
1 14
111 0
end_mutex_group
begin_mutex_group
bw
2
1 14
113 0
end_mutex_group
begin_mutex_group
bw
2
1 14
115 0
end_mutex_group
begin_mutex_group
bw
2
1 14
117 0
end_mutex_group
begin_mutex_group
bw
2
1 14
119 0
end_mutex_group
begin_mutex_group
bw
2
1 14
121 0
end_mutex_group
begin_mutex_group
bw
2
1 14
123 0
end_mutex_group
begin_mutex_group
bw
2
1 14
125 0
end_mutex_group
begin_mutex_group
bw
2
1 14
127 0
end_mutex_group
begin_mutex_group
bw
2
1 14
129 0
end_mutex_group
begin_mutex_group
bw
2
1 14
131 0
end_mutex_group
begin_mutex_group
bw
2
1 14
133 0
end_mutex_group
begin_mutex_group
bw
2
1 14
135 0
end_mutex_group
begin_mutex_group
bw
2
1 14
137 0
end_mutex_group
begin_mutex_group
bw
2
1 14
139 0
end_mutex_group
begin_mutex_group
bw
2
1 14
141 0
end_mutex_group
begin_mutex_group
bw
2
1 14
143 0
end_mutex_group
begin_mutex_group
bw
2
1 14
145 0
end_mutex_group
begin_mutex_group
bw
2
1 14
147 0
end_mutex_group
begin_mutex_group
bw
2
1 14
149 0
end_mutex_group
begin_mutex_group
bw
2
1 15
3 0
end_mutex_group
begin_mutex_group
bw
2
1 15
5 0
end_mutex_group
begin_mutex_group
bw
2
1 15
7 0
end_mutex_group
begin_mutex_group
bw
2
1 15
9 0
end_mutex_group
begin_mutex_group
bw
2
1 15
11 0
end_mutex_group
begin_mutex_group
bw
2
1 15
13 0
end_mutex_group
begin_mutex_group
bw
2
1 15
15 0
end_mutex_group
begin_mutex_group
bw
2
1 15
17 0
end_mutex_group
begin_mutex_group
bw
2
1 15
19 0
end_mutex_group
begin_mutex_group
bw
2
1 15
21 0
end_mutex_group
begin_mutex_group
bw
2
1 15
23 0
end_mutex_group
begin_mutex_group
bw
2
1 15
25 0
end_mutex_group
begin_mutex_group
bw
2
1 15
27 0
end_mutex_group
begin_mutex_group
bw
2
1 15
29 0
end_mutex_group
begin_mutex_group
bw
2
1 15
31 0
end_mutex_group
begin_mutex_group
bw
2
1 15
33 0
end_mutex_group
begin_mutex_group
bw
2
1 15
35 0
end_mutex_group
begin_mutex_group
bw
2
1 15
37 0
end_mutex_group
begin_mutex_group
bw
2
1 15
39 0
end_mutex_group
begin_mutex_group
bw
2
1 15
41 0
end_mutex_group
begin_mutex_group
bw
2
1 15
43 0
end_mutex_group
begin_mutex_group
bw
2
1 15
45 0
end_mutex_group
begin_mutex_group
bw
2
1 15
47 0
end_mutex_group
begin_mutex_group
bw
2
1 15
49 0
end_mutex_group
begin_mutex_group
bw
2
1 15
51 0
end_mutex_group
begin_mutex_group
bw
2
1 15
53 0
end_mutex_group
begin_mutex_group
bw
2
1 15
55 0
end_mutex_group
begin_mutex_group
bw
2
1 15
57 0
end_mutex_group
begin_mutex_group
bw
2
1 15
59 0
end_mutex_group
begin_mutex_group
bw
2
1 15
61 0
end_mutex_group
begin_mutex_group
bw
2
1 15
63 0
end_mutex_group
begin_mutex_group
bw
2
1 15
65 0
end_mutex_group
begin_mutex_group
bw
2
1 15
67 0
end_mutex_group
begin_mutex_group
bw
2
1 15
69 0
end_mutex_group
begin_mutex_group
bw
2
1 15
71 0
end_mutex_group
begin_mutex_group
bw
2
1 15
73 0
end_mutex_group
begin_mutex_group
bw
2
1 15
75 0
end_mutex_group
begin_mutex_group
bw
2
1 15
77 0
end_mutex_group
begin_mutex_group
bw
2
1 15
79 0
end_mutex_group
begin_mutex_group
bw
2
1 15
81 0
end_mutex_group
begin_mutex_group
bw
2
1 15
83 0
end_mutex_group
begin_mutex_group
bw
2
1 15
85 0
end_mutex_group
begin_mutex_group
bw
2
1 15
87 0
end_mutex_group
begin_mutex_group
bw
2
1 15
89 0
end_mutex_group
begin_mutex_group
bw
2
1 15
91 0
end_mutex_group
begin_mutex_group
bw
2
1 15
93 0
end_mutex_group
begin_mutex_group
bw
2
1 15
95 0
end_mutex_group
begin_mutex_group
bw
2
1 15
97 0
end_mutex_group
begin_mutex_group
bw
2
1 15
99 0
end_mutex_group
begin_mutex_group
bw
2
1 15
101 0
end_mutex_group
begin_mutex_group
bw
2
1 15
103 0
end_mutex_group
begin_mutex_group
bw
2
1 15
105 0
end_mutex_group
begin_mutex_group
bw
2
1 15
107 0
end_mutex_group
begin_mutex_group
bw
2
1 15
109 0
end_mutex_group
begin_mutex_group
bw
2
1 15
111 0
end_mutex_group
begin_mutex_group
bw
2
1 15
113 0
end_mutex_group
begin_mutex_group
bw
2
1 15
115 0
end_mutex_group
begin_mutex_group
bw
2
1 15
117 0
end_mutex_group
begin_mutex_group
bw
2
1 15
119 0
end_mutex_group
begin_mutex_group
bw
2
1 15
121 0
end_mutex_group
begin_mutex_group
bw
2
1 15
123 0
end_mutex_group
begin_mutex_group
bw
2
1 15
125 0
end_mutex_group
begin_mutex_group
bw
2
1 15
127 0
end_mutex_group
begin_mutex_group
bw
2
1 15
129 0
end_mutex_group
begin_mutex_group
bw
2
1 15
131 0
end_mutex_group
begin_mutex_group
bw
2
1 15
133 0
end_mutex_group
begin_mutex_group
bw
2
1 15
135 0
end_mutex_group
begin_mutex_group
bw
2
1 15
137 0
end_mutex_group
begin_mutex_group
bw
2
1 15
139 0
end_mutex_group
begin_mutex_group
bw
2
1 15
141 0
end_mutex_group
begin_mutex_group
bw
2
1 15
143 0
end_mutex_group
begin_mutex_group
bw
2
1 15
145 0
end_mutex_group
begin_mutex_group
bw
2
1 15
147 0
end_mutex_group
begin_mutex_group
bw
2
1 15
149 0
end_mutex_group
begin_mutex_group
bw
2
1 16
3 0
end_mutex_group
begin_mutex_group
bw
2
1 16
5 0
end_mutex_group
begin_mutex_group
bw
2
1 16
7 0
end_mutex_group
begin_mutex_group
bw
2
1 16
9 0
end_mutex_group
begin_mutex_group
bw
2
1 16
11 0
end_mutex_group
begin_mutex_group
bw
2
1 16
13 0
end_mutex_group
begin_mutex_group
bw
2
1 16
15 0
end_mutex_group
begin_mutex_group
bw
2
1 16
17 0
end_mutex_group
begin_mutex_group
bw
2
1 16
19 0
end_mutex_group
begin_mutex_group
bw
2
1 16
21 0
end_mutex_group
begin_mutex_group
bw
2
1 16
23 0
end_mutex_group
begin_mutex_group
bw
2
1 16
25 0
end_mutex_group
begin_mutex_group
bw
2
1 16
27 0
end_mutex_group
begin_mutex_group
bw
2
1 16
29 0
end_mutex_group
begin_mutex_group
bw
2
1 16
31 0
end_mutex_group
begin_mutex_group
bw
2
1 16
33 0
end_mutex_group
begin_mutex_group
bw
2
1 16
35 0
end_mutex_group
begin_mutex_group
bw
2
1 16
37 0
end_mutex_group
begin_mutex_group
bw
2
1 16
39 0
end_mutex_group
begin_mutex_group
bw
2
1 16
41 0
end_mutex_group
begin_mutex_group
bw
2
1 16
43 0
end_mutex_group
begin_mutex_group
bw
2
1 16
45 0
end_mutex_group
begin_mutex_group
bw
2
1 16
47 0
end_mutex_group
begin_mutex_group
bw
2
1 16
49 0
end_mutex_group
begin_mutex_group
bw
2
1 16
51 0
end_mutex_group
begin_mutex_group
bw
2
1 16
53 0
end_mutex_group
begin_mutex_group
bw
2
1 16
55 0
end_mutex_group
begin_mutex_group
bw
2
1 16
57 0
end_mutex_group
begin_mutex_group
bw
2
1 16
59 0
end_mutex_group
begin_mutex_group
bw
2
1 16
61 0
end_mutex_group
begin_mutex_group
bw
2
1 16
63 0
end_mutex_group
begin_mutex_group
bw
2
1 16
65 0
end_mutex_group
begin_mutex_group
bw
2
1 16
67 0
end_mutex_group
begin_mutex_group
bw
2
1 16
69 0
end_mutex_group
begin_mutex_group
bw
2
1 16
71 0
end_mutex_group
begin_mutex_group
bw
2
1 16
73 0
end_mutex_group
begin_mutex_group
bw
2
1 16
75 0
end_mutex_group
begin_mutex_group
bw
2
1 16
77 0
end_mutex_group
begin_mutex_group
bw
2
1 16
79 0
end_mutex_group
begin_mutex_group
bw
2
1 16
81 0
end_mutex_group
begin_mutex_group
bw
2
1 16
83 0
end_mutex_group
begin_mutex_group
bw
2
1 16
85 0
end_mutex_group
begin_mutex_group
bw
2
1 16
87 0
end_mutex_group
begin_mutex_group
bw
2
1 16
89 0
end_mutex_group
begin_mutex_group
bw
2
1 16
91 0
end_mutex_group
begin_mutex_group
bw
2
1 16
93 0
end_mutex_group
begin_mutex_group
bw
2
1 16
95 0
end_mutex_group
begin_mutex_group
bw
2
1 16
97 0
end_mutex_group
begin_mutex_group
bw
2
1 16
99 0
end_mutex_group
begin_mutex_group
bw
2
1 16
101 0
end_mutex_group
begin_mutex_group
bw
2
1 16
103 0
end_mutex_group
begin_mutex_group
bw
2
1 16
105 0
end_mutex_group
begin_mutex_group
bw
2
1 16
107 0
end_mutex_group
begin_mutex_group
bw
2
1 16
109 0
end_mutex_group
begin_mutex_group
bw
2
1 16
111 0
end_mutex_group
begin_mutex_group
bw
2
1 16
113 0
end_mutex_group
begin_mutex_group
bw
2
1 16
115 0
end_mutex_group
begin_mutex_group
bw
2
1 16
117 0
end_mutex_group
begin_mutex_group
bw
2
1 16
119 0
end_mutex_group
begin_mutex_group
bw
2
1 16
121 0
end_mutex_group
begin_mutex_group
bw
2
1 16
123 0
end_mutex_group
begin_mutex_group
bw
2
1 16
125 0
end_mutex_group
begin_mutex_group
bw
2
1 16
127 0
end_mutex_group
begin_mutex_group
bw
2
1 16
129 0
end_mutex_group
begin_mutex_group
bw
2
1 16
131 0
end_mutex_group
begin_mutex_group
bw
2
1 16
133 0
end_mutex_group
begin_mutex_group
bw
2
1 16
135 0
end_mutex_group
begin_mutex_group
bw
2
1 16
137 0
end_mutex_group
begin_mutex_group
bw
2
1 16
139 0
end_mutex_group
begin_mutex_group
bw
2
1 16
141 0
end_mutex_group
begin_mutex_group
bw
2
1 16
143 0
end_mutex_group
begin_mutex_group
bw
2
1 16
145 0
end_mutex_group
begin_mutex_group
bw
2
1 16
147 0
end_mutex_group
begin_mutex_group
bw
2
1 16
149 0
end_mutex_group
begin_mutex_group
bw
2
1 17
3 0
end_mutex_group
begin_mutex_group
bw
2
1 17
5 0
end_mutex_group
begin_mutex_group
bw
2
1 17
7 0
end_mutex_group
begin_mutex_group
bw
2
1 17
9 0
end_mutex_group
begin_mutex_group
bw
2
1 17
11 0
end_mutex_group
begin_mutex_group
bw
2
1 17
13 0
end_mutex_group
begin_mutex_group
bw
2
1 17
15 0
end_mutex_group
begin_mutex_group
bw
2
1 17
17 0
end_mutex_group
begin_mutex_group
bw
2
1 17
19 0
end_mutex_group
begin_mutex_group
bw
2
1 17
21 0
end_mutex_group
begin_mutex_group
bw
2
1 17
23 0
end_mutex_group
begin_mutex_group
bw
2
1 17
25 0
end_mutex_group
begin_mutex_group
bw
2
1 17
27 0
end_mutex_group
begin_mutex_group
bw
2
1 17
29 0
end_mutex_group
begin_mutex_group
bw
2
1 17
31 0
end_mutex_group
begin_mutex_group
bw
2
1 17
33 0
end_mutex_group
begin_mutex_group
bw
2
1 17
35 0
end_mutex_group
begin_mutex_group
bw
2
1 17
37 0
end_mutex_group
begin_mutex_group
bw
2
1 17
39 0
end_mutex_group
begin_mutex_group
bw
2
1 17
41 0
end_mutex_group
begin_mutex_group
bw
2
1 17
43 0
end_mutex_group
begin_mutex_group
bw
2
1 17
45 0
end_mutex_group
begin_mutex_group
bw
2
1 17
47 0
end_mutex_group
begin_mutex_group
bw
2
1 17
49 0
end_mutex_group
begin_mutex_group
bw
2
1 17
51 0
end_mutex_group
begin_mutex_group
bw
2
1 17
53 0
end_mutex_group
begin_mutex_group
bw
2
1 17
55 0
end_mutex_group
begin_mutex_group
bw
2
1 17
57 0
end_mutex_group
begin_mutex_group
bw
2
1 17
59 0
end_mutex_group
begin_mutex_group
bw
2
1 17
61 0
end_mutex_group
begin_mutex_group
bw
2
1 17
63 0
end_mutex_group
begin_mutex_group
bw
2
1 17
65 0
end_mutex_group
begin_mutex_group
bw
2
1 17
67 0
end_mutex_group
begin_mutex_group
bw
2
1 17
69 0
end_mutex_group
begin_mutex_group
bw
2
1 17
71 0
end_mutex_group
begin_mutex_group
bw
2
1 17
73 0
end_mutex_group
begin_mutex_group
bw
2
1 17
75 0
end_mutex_group
begin_mutex_group
bw
2
1 17
77 0
end_mutex_group
begin_mutex_group
bw
2
1 17
79 0
end_mutex_group
begin_mutex_group
bw
2
1 17
81 0
end_mutex_group
begin_mutex_group
bw
2
1 17
83 0
end_mutex_group
begin_mutex_group
bw
2
1 17
85 0
end_mutex_group
begin_mutex_group
bw
2
1 17
87 0
end_mutex_group
begin_mutex_group
bw
2
1 17
89 0
end_mutex_group
begin_mutex_group
bw
2
1 17
91 0
end_mutex_group
begin_mutex_group
bw
2
1 17
93 0
end_mutex_group
begin_mutex_group
bw
2
1 17
95 0
end_mutex_group
begin_mutex_group
bw
2
1 17
97 0
end_mutex_group
begin_mutex_group
bw
2
1 17
99 0
end_mutex_group
begin_mutex_group
bw
2
1 17
101 0
end_mutex_group
begin_mutex_group
bw
2
1 17
103 0
end_mutex_group
begin_mutex_group
bw
2
1 17
105 0
end_mutex_group
begin_mutex_group
bw
2
1 17
107 0
end_mutex_group
begin_mutex_group
bw
2
1 17
109 0
end_mutex_group
begin_mutex_group
bw
2
1 17
111 0
end_mutex_group
begin_mutex_group
bw
2
1 17
113 0
end_mutex_group
begin_mutex_group
bw
2
1 17
115 0
end_mutex_group
begin_mutex_group
bw
2
1 17
117 0
end_mutex_group
begin_mutex_group
bw
2
1 17
119 0
end_mutex_group
begin_mutex_group
bw
2
1 17
121 0
end_mutex_group
begin_mutex_group
bw
2
1 17
123 0
end_mutex_group
begin_mutex_group
bw
2
1 17
125 0
end_mutex_group
begin_mutex_group
bw
2
1 17
127 0
end_mutex_group
begin_mutex_group
bw
2
1 17
129 0
end_mutex_group
begin_mutex_group
bw
2
1 17
131 0
end_mutex_group
begin_mutex_group
bw
2
1 17
133 0
end_mutex_group
begin_mutex_group
bw
2
1 17
135 0
end_mutex_group
begin_mutex_group
bw
2
1 17
137 0
end_mutex_group
begin_mutex_group
bw
2
1 17
139 0
end_mutex_group
begin_mutex_group
bw
2
1 17
141 0
end_mutex_group
begin_mutex_group
bw
2
1 17
143 0
end_mutex_group
begin_mutex_group
bw
2
1 17
145 0
end_mutex_group
begin_mutex_group
bw
2
1 17
147 0
end_mutex_group
begin_mutex_group
bw
2
1 17
149 0
end_mutex_group
begin_mutex_group
bw
2
1 18
3 0
end_mutex_group
begin_mutex_group
bw
2
1 18
5 0
end_mutex_group
begin_mutex_group
bw
2
1 18
7 0
end_mutex_group
begin_mutex_group
bw
2
1 18
9 0
end_mutex_group
begin_mutex_group
bw
2
1 18
11 0
end_mutex_group
begin_mutex_group
bw
2
1 18
13 0
end_mutex_group
begin_mutex_group
bw
2
1 18
15 0
end_mutex_group
begin_mutex_group
bw
2
1 18
17 0
end_mutex_group
begin_mutex_group
bw
2
1 18
19 0
end_mutex_group
begin_mutex_group
bw
2
1 18
21 0
end_mutex_group
begin_mutex_group
bw
2
1 18
23 0
end_mutex_group
begin_mutex_group
bw
2
1 18
25 0
end_mutex_group
begin_mutex_group
bw
2
1 18
27 0
end_mutex_group
begin_mutex_group
bw
2
1 18
29 0
end_mutex_group
begin_mutex_group
bw
2
1 18
31 0
end_mutex_group
begin_mutex_group
bw
2
1 18
33 0
end_mutex_group
begin_mutex_group
bw
2
1 18
35 0
end_mutex_group
begin_mutex_group
bw
2
1 18
37 0
end_mutex_group
begin_mutex_group
bw
2
1 18
39 0
end_mutex_group
begin_mutex_group
bw
2
1 18
41 0
end_mutex_group
begin_mutex_group
bw
2
1 18
43 0
end_mutex_group
begin_mutex_group
bw
2
1 18
45 0
end_mutex_group
begin_mutex_group
bw
2
1 18
47 0
end_mutex_group
begin_mutex_group
bw
2
1 18
49 0
end_mutex_group
begin_mutex_group
bw
2
1 18
51 0
end_mutex_group
begin_mutex_group
bw
2
1 18
53 0
end_mutex_group
begin_mutex_group
bw
2
1 18
55 0
end_mutex_group
begin_mutex_group
bw
2
1 18
57 0
end_mutex_group
begin_mutex_group
bw
2
1 18
59 0
end_mutex_group
begin_mutex_group
bw
2
1 18
61 0
end_mutex_group
begin_mutex_group
bw
2
1 18
63 0
end_mutex_group
begin_mutex_group
bw
2
1 18
65 0
end_mutex_group
begin_mutex_group
bw
2
1 18
67 0
end_mutex_group
begin_mutex_group
bw
2
1 18
69 0
end_mutex_group
begin_mutex_group
bw
2
1 18
71 0
end_mutex_group
begin_mutex_group
bw
2
1 18
73 0
end_mutex_group
begin_mutex_group
bw
2
1 18
75 0
end_mutex_group
begin_mutex_group
bw
2
1 18
77 0
end_mutex_group
begin_mutex_group
bw
2
1 18
79 0
end_mutex_group
begin_mutex_group
bw
2
1 18
81 0
end_mutex_group
begin_mutex_group
bw
2
1 18
83 0
end_mutex_group
begin_mutex_group
bw
2
1 18
85 0
end_mutex_group
begin_mutex_group
bw
2
1 18
87 0
end_mutex_group
begin_mutex_group
bw
2
1 18
89 0
end_mutex_group
begin_mutex_group
bw
2
1 18
91 0
end_mutex_group
begin_mutex_group
bw
2
1 18
93 0
end_mutex_group
begin_mutex_group
bw
2
1 18
95 0
end_mutex_group
begin_mutex_group
bw
2
1 18
97 0
end_mutex_group
begin_mutex_group
bw
2
1 18
99 0
end_mutex_group
begin_mutex_group
bw
2
1 18
101 0
end_mutex_group
begin_mutex_group
bw
2
1 18
103 0
end_mutex_group
begin_mutex_group
bw
2
1 18
105 0
end_mutex_group
begin_mutex_group
bw
2
1 18
107 0
end_mutex_group
begin_mutex_group
bw
2
1 18
109 0
end_mutex_group
begin_mutex_group
bw
2
1 18
111 0
end_mutex_group
begin_mutex_group
bw
2
1 18
113 0
end_mutex_group
begin_mutex_group
bw
2
1 18
115 0
end_mutex_group
begin_mutex_group
bw
2
1 18
117 0
end_mutex_group
begin_mutex_group
bw
2
1 18
119 0
end_mutex_group
begin_mutex_group
bw
2
1 18
121 0
end_mutex_group
begin_mutex_group
bw
2
1 18
123 0
end_mutex_group
begin_mutex_group
bw
2
1 18
125 0
end_mutex_group
begin_mutex_group
bw
2
1 18
127 0
end_mutex_group
begin_mutex_group
bw
2
1 18
129 0
end_mutex_group
begin_mutex_group
bw
2
1 18
131 0
end_mutex_group
begin_mutex_group
bw
2
1 18
133 0
end_mutex_group
begin_mutex_group
bw
2
1 18
135 0
end_mutex_group
begin_mutex_group
bw
2
1 18
137 0
end_mutex_group
begin_mutex_group
bw
2
1 18
139 0
end_mutex_group
begin_mutex_group
bw
2
1 18
141 0
end_mutex_group
begin_mutex_group
bw
2
1 18
143 0
end_mutex_group
begin_mutex_group
bw
2
1 18
145 0
end_mutex_group
begin_mutex_group
bw
2
1 18
147 0
end_mutex_group
begin_mutex_group
bw
2
1 18
149 0
end_mutex_group
begin_mutex_group
bw
2
1 19
3 0
end_mutex_group
begin_mutex_group
bw
2
1 19
5 0
end_mutex_group
begin_mutex_group
bw
2
1 19
7 0
end_mutex_group
begin_mutex_group
bw
2
1 19
9 0
end_mutex_group
begin_mutex_group
bw
2
1 19
11 0
end_mutex_group
begin_mutex_group
bw
2
1 19
13 0
end_mutex_group
begin_mutex_group
bw
2
1 19
15 0
end_mutex_group
begin_mutex_group
bw
2
1 19
17 0
end_mutex_group
begin_mutex_group
bw
2
1 19
19 0
end_mutex_group
begin_mutex_group
bw
2
1 19
21 0
end_mutex_group
begin_mutex_group
bw
2
1 19
23 0
end_mutex_group
begin_mutex_group
bw
2
1 19
25 0
end_mutex_group
begin_mutex_group
bw
2
1 19
27 0
end_mutex_group
begin_mutex_group
bw
2
1 19
29 0
end_mutex_group
begin_mutex_group
bw
2
1 19
31 0
end_mutex_group
begin_mutex_group
bw
2
1 19
33 0
end_mutex_group
begin_mutex_group
bw
2
1 19
35 0
end_mutex_group
begin_mutex_group
bw
2
1 19
37 0
end_mutex_group
begin_mutex_group
bw
2
1 19
39 0
end_mutex_group
begin_mutex_group
bw
2
1 19
41 0
end_mutex_group
begin_mutex_group
bw
2
1 19
43 0
end_mutex_group
begin_mutex_group
bw
2
1 19
45 0
end_mutex_group
begin_mutex_group
bw
2
1 19
47 0
end_mutex_group
begin_mutex_group
bw
2
1 19
49 0
end_mutex_group
begin_mutex_group
bw
2
1 19
51 0
end_mutex_group
begin_mutex_group
bw
2
1 19
53 0
end_mutex_group
begin_mutex_group
bw
2
1 19
55 0
end_mutex_group
begin_mutex_group
bw
2
1 19
57 0
end_mutex_group
begin_mutex_group
bw
2
1 19
59 0
end_mutex_group
begin_mutex_group
bw
2
1 19
61 0
end_mutex_group
begin_mutex_group
bw
2
1 19
63 0
end_mutex_group
begin_mutex_group
bw
2
1 19
65 0
end_mutex_group
begin_mutex_group
bw
2
1 19
67 0
end_mutex_group
begin_mutex_group
bw
2
1 19
69 0
end_mutex_group
begin_mutex_group
bw
2
1 19
71 0
end_mutex_group
begin_mutex_group
bw
2
1 19
73 0
end_mutex_group
begin_mutex_group
bw
2
1 19
75 0
end_mutex_group
begin_mutex_group
bw
2
1 19
77 0
end_mutex_group
begin_mutex_group
bw
2
1 19
79 0
end_mutex_group
begin_mutex_group
bw
2
1 19
81 0
end_mutex_group
begin_mutex_group
bw
2
1 19
83 0
end_mutex_group
begin_mutex_group
bw
2
1 19
85 0
end_mutex_group
begin_mutex_group
bw
2
1 19
87 0
end_mutex_group
begin_mutex_group
bw
2
1 19
89 0
end_mutex_group
begin_mutex_group
bw
2
1 19
91 0
end_mutex_group
begin_mutex_group
bw
2
1 19
93 0
end_mutex_group
begin_mutex_group
bw
2
1 19
95 0
end_mutex_group
begin_mutex_group
bw
2
1 19
97 0
end_mutex_group
begin_mutex_group
bw
2
1 19
99 0
end_mutex_group
begin_mutex_group
bw
2
1 19
101 0
end_mutex_group
begin_mutex_group
bw
2
1 19
103 0
end_mutex_group
begin_mutex_group
bw
2
1 19
105 0
end_mutex_group
begin_mutex_group
bw
2
1 19
107 0
end_mutex_group
begin_mutex_group
bw
2
1 19
109 0
end_mutex_group
begin_mutex_group
bw
2
1 19
111 0
end_mutex_group
begin_mutex_group
bw
2
1 19
113 0
end_mutex_group
begin_mutex_group
bw
2
1 19
115 0
end_mutex_group
begin_mutex_group
bw
2
1 19
117 0
end_mutex_group
begin_mutex_group
bw
2
1 19
119 0
end_mutex_group
begin_mutex_group
bw
2
1 19
121 0
end_mutex_group
begin_mutex_group
bw
2
1 19
123 0
end_mutex_group
begin_mutex_group
bw
2
1 19
125 0
end_mutex_group
begin_mutex_group
bw
2
1 19
127 0
end_mutex_group
begin_mutex_group
bw
2
1 19
129 0
end_mutex_group
begin_mutex_group
bw
2
1 19
131 0
end_mutex_group
begin_mutex_group
bw
2
1 19
133 0
end_mutex_group
begin_mutex_group
bw
2
1 19
135 0
end_mutex_group
begin_mutex_group
bw
2
1 19
137 0
end_mutex_group
begin_mutex_group
bw
2
1 19
139 0
end_mutex_group
begin_mutex_group
bw
2
1 19
141 0
end_mutex_group
begin_mutex_group
bw
2
1 19
143 0
end_mutex_group
begin_mutex_group
bw
2
1 19
145 0
end_mutex_group
begin_mutex_group
bw
2
1 19
147 0
end_mutex_group
begin_mutex_group
bw
2
1 19
149 0
end_mutex_group
begin_mutex_group
bw
2
1 20
3 0
end_mutex_group
begin_mutex_group
bw
2
1 20
5 0
end_mutex_group
begin_mutex_group
bw
2
1 20
7 0
end_mutex_group
begin_mutex_group
bw
2
1 20
9 0
end_mutex_group
begin_mutex_group
bw
2
1 20
11 0
end_mutex_group
begin_mutex_group
bw
2
1 20
13 0
end_mutex_group
begin_mutex_group
bw
2
1 20
15 0
end_mutex_group
begin_mutex_group
bw
2
1 20
17 0
end_mutex_group
begin_mutex_group
bw
2
1 20
19 0
end_mutex_group
begin_mutex_group
bw
2
1 20
21 0
end_mutex_group
begin_mutex_group
bw
2
1 20
23 0
end_mutex_group
begin_mutex_group
bw
2
1 20
25 0
end_mutex_group
begin_mutex_group
bw
2
1 20
27 0
end_mutex_group
begin_mutex_group
bw
2
1 20
29 0
end_mutex_group
begin_mutex_group
bw
2
1 20
31 0
end_mutex_group
begin_mutex_group
bw
2
1 20
33 0
end_mutex_group
begin_mutex_group
bw
2
1 20
35 0
end_mutex_group
begin_mutex_group
bw
2
1 20
37 0
end_mutex_group
begin_mutex_group
bw
2
1 20
39 0
end_mutex_group
begin_mutex_group
bw
2
1 20
41 0
end_mutex_group
begin_mutex_group
bw
2
1 20
43 0
end_mutex_group
begin_mutex_group
bw
2
1 20
45 0
end_mutex_group
begin_mutex_group
bw
2
1 20
47 0
end_mutex_group
begin_mutex_group
bw
2
1 20
49 0
end_mutex_group
begin_mutex_group
bw
2
1 20
51 0
end_mutex_group
begin_mutex_group
bw
2
1 20
53 0
end_mutex_group
begin_mutex_group
bw
2
1 20
55 0
end_mutex_group
begin_mutex_group
bw
2
1 20
57 0
end_mutex_group
begin_mutex_group
bw
2
1 20
59 0
end_mutex_group
begin_mutex_group
bw
2
1 20
61 0
end_mutex_group
begin_mutex_group
bw
2
1 20
63 0
end_mutex_group
begin_mutex_group
bw
2
1 20
65 0
end_mutex_group
begin_mutex_group
bw
2
1 20
67 0
end_mutex_group
begin_mutex_group
bw
2
1 20
69 0
end_mutex_group
begin_mutex_group
bw
2
1 20
71 0
end_mutex_group
begin_mutex_group
bw
2
1 20
73 0
end_mutex_group
begin_mutex_group
bw
2
1 20
75 0
end_mutex_group
begin_mutex_group
bw
2
1 20
77 0
end_mutex_group
begin_mutex_group
bw
2
1 20
79 0
end_mutex_group
begin_mutex_group
bw
2
1 20
81 0
end_mutex_group
begin_mutex_group
bw
2
1 20
83 0
end_mutex_group
begin_mutex_group
bw
2
1 20
85 0
end_mutex_group
begin_mutex_group
bw
2
1 20
87 0
end_mutex_group
begin_mutex_group
bw
2
1 20
89 0
end_mutex_group
begin_mutex_group
bw
2
1 20
91 0
end_mutex_group
begin_mutex_group
bw
2
1 20
93 0
end_mutex_group
begin_mutex_group
bw
2
1 20
95 0
end_mutex_group
begin_mutex_group
bw
2
1 20
97 0
end_mutex_group
begin_mutex_group
bw
2
1 20
99 0
end_mutex_group
begin_mutex_group
bw
2
1 20
101 0
end_mutex_group
begin_mutex_group
bw
2
1 20
103 0
end_mutex_group
begin_mutex_group
bw
2
1 20
105 0
end_mutex_group
begin_mutex_group
bw
2
1 20
107 0
end_mutex_group
begin_mutex_group
bw
2
1 20
109 0
end_mutex_group
begin_mutex_group
bw
2
1 20
111 0
end_mutex_group
begin_mutex_group
bw
2
1 20
113 0
end_mutex_group
begin_mutex_group
bw
2
1 20
115 0
end_mutex_group
begin_mutex_group
bw
2
1 20
117 0
end_mutex_group
begin_mutex_group
bw
2
1 20
119 0
end_mutex_group
begin_mutex_group
bw
2
1 20
121 0
end_mutex_group
begin_mutex_group
bw
2
1 20
123 0
end_mutex_group
begin_mutex_group
bw
2
1 20
125 0
end_mutex_group
begin_mutex_group
bw
2
1 20
127 0
end_mutex_group
begin_mutex_group
bw
2
1 20
129 0
end_mutex_group
begin_mutex_group
bw
2
1 20
131 0
end_mutex_group
begin_mutex_group
bw
2
1 20
133 0
end_mutex_group
begin_mutex_group
bw
2
1 20
135 0
end_mutex_group
begin_mutex_group
bw
2
1 20
137 0
end_mutex_group
begin_mutex_group
bw
2
1 20
139 0
end_mutex_group
begin_mutex_group
bw
2
1 20
141 0
end_mutex_group
begin_mutex_group
bw
2
1 20
143 0
end_mutex_group
begin_mutex_group
bw
2
1 20
145 0
end_mutex_group
begin_mutex_group
bw
2
1 20
147 0
end_mutex_group
begin_mutex_group
bw
2
1 20
149 0
end_mutex_group
begin_mutex_group
bw
2
1 21
3 0
end_mutex_group
begin_mutex_group
bw
2
1 21
5 0
end_mutex_group
begin_mutex_group
bw
2
1 21
7 0
end_mutex_group
begin_mutex_group
bw
2
1 21
9 0
end_mutex_group
begin_mutex_group
bw
2
1 21
11 0
end_mutex_group
begin_mutex_group
bw
2
1 21
13 0
end_mutex_group
begin_mutex_group
bw
2
1 21
15 0
end_mutex_group
begin_mutex_group
bw
2
1 21
17 0
end_mutex_group
begin_mutex_group
bw
2
1 21
19 0
end_mutex_group
begin_mutex_group
bw
2
1 21
21 0
end_mutex_group
begin_mutex_group
bw
2
1 21
23 0
end_mutex_group
begin_mutex_group
bw
2
1 21
25 0
end_mutex_group
begin_mutex_group
bw
2
1 21
27 0
end_mutex_group
begin_mutex_group
bw
2
1 21
29 0
end_mutex_group
begin_mutex_group
bw
2
1 21
31 0
end_mutex_group
begin_mutex_group
bw
2
1 21
33 0
end_mutex_group
begin_mutex_group
bw
2
1 21
35 0
end_mutex_group
begin_mutex_group
bw
2
1 21
37 0
end_mutex_group
begin_mutex_group
bw
2
1 21
39 0
end_mutex_group
begin_mutex_group
bw
2
1 21
41 0
end_mutex_group
begin_mutex_group
bw
2
1 21
43 0
end_mutex_group
begin_mutex_group
bw
2
1 21
45 0
end_mutex_group
begin_mutex_group
bw
2
1 21
47 0
end_mutex_group
begin_mutex_group
bw
2
1 21
49 0
end_mutex_group
begin_mutex_group
bw
2
1 21
51 0
end_mutex_group
begin_mutex_group
bw
2
1 21
53 0
end_mutex_group
begin_mutex_group
bw
2
1 21
55 0
end_mutex_group
begin_mutex_group
bw
2
1 21
57 0
end_mutex_group
begin_mutex_group
bw
2
1 21
59 0
end_mutex_group
begin_mutex_group
bw
2
1 21
61 0
end_mutex_group
begin_mutex_group
bw
2
1 21
63 0
end_mutex_group
begin_mutex_group
bw
2
1 21
65 0
end_mutex_group
begin_mutex_group
bw
2
1 21
67 0
end_mutex_group
begin_mutex_group
bw
2
1 21
69 0
end_mutex_group
begin_mutex_group
bw
2
1 21
71 0
end_mutex_group
begin_mutex_group
bw
2
1 21
73 0
end_mutex_group
begin_mutex_group
bw
2
1 21
75 0
end_mutex_group
begin_mutex_group
bw
2
1 21
77 0
end_mutex_group
begin_mutex_group
bw
2
1 21
79 0
end_mutex_group
begin_mutex_group
bw
2
1 21
81 0
end_mutex_group
begin_mutex_group
bw
2
1 21
83 0
end_mutex_group
begin_mutex_group
bw
2
1 21
85 0
end_mutex_group
begin_mutex_group
bw
2
1 21
87 0
end_mutex_group
begin_mutex_group
bw
2
1 21
89 0
end_mutex_group
begin_mutex_group
bw
2
1 21
91 0
end_mutex_group
begin_mutex_group
bw
2
1 21
93 0
end_mutex_group
begin_mutex_group
bw
2
1 21
95 0
end_mutex_group
begin_mutex_group
bw
2
1 21
97 0
end_mutex_group
begin_mutex_group
bw
2
1 21
99 0
end_mutex_group
begin_mutex_group
bw
2
1 21
101 0
end_mutex_group
begin_mutex_group
bw
2
1 21
103 0
end_mutex_group
begin_mutex_group
bw
2
1 21
105 0
end_mutex_group
begin_mutex_group
bw
2
1 21
107 0
end_mutex_group
begin_mutex_group
bw
2
1 21
109 0
end_mutex_group
begin_mutex_group
bw
2
1 21
111 0
end_mutex_group
begin_mutex_group
bw
2
1 21
113 0
end_mutex_group
begin_mutex_group
bw
2
1 21
115 0
end_mutex_group
begin_mutex_group
bw
2
1 21
117 0
end_mutex_group
begin_mutex_group
bw
2
1 21
119 0
end_mutex_group
begin_mutex_group
bw
2
1 21
121 0
end_mutex_group
begin_mutex_group
bw
2
1 21
123 0
end_mutex_group
begin_mutex_group
bw
2
1 21
125 0
end_mutex_group
begin_mutex_group
bw
2
1 21
127 0
end_mutex_group
begin_mutex_group
bw
2
1 21
129 0
end_mutex_group
begin_mutex_group
bw
2
1 21
131 0
end_mutex_group
begin_mutex_group
bw
2
1 21
133 0
end_mutex_group
begin_mutex_group
bw
2
1 21
135 0
end_mutex_group
begin_mutex_group
bw
2
1 21
137 0
end_mutex_group
begin_mutex_group
bw
2
1 21
139 0
end_mutex_group
begin_mutex_group
bw
2
1 21
141 0
end_mutex_group
begin_mutex_group
bw
2
1 21
143 0
end_mutex_group
begin_mutex_group
bw
2
1 21
145 0
end_mutex_group
begin_mutex_group
bw
2
1 21
147 0
end_mutex_group
begin_mutex_group
bw
2
1 21
149 0
end_mutex_group
begin_mutex_group
bw
2
1 22
3 0
end_mutex_group
begin_mutex_group
bw
2
1 22
5 0
end_mutex_group
begin_mutex_group
bw
2
1 22
7 0
end_mutex_group
begin_mutex_group
bw
2
1 22
9 0
end_mutex_group
begin_mutex_group
bw
2
1 22
11 0
end_mutex_group
begin_mutex_group
bw
2
1 22
13 0
end_mutex_group
begin_mutex_group
bw
2
1 22
15 0
end_mutex_group
begin_mutex_group
bw
2
1 22
17 0
end_mutex_group
begin_mutex_group
bw
2
1 22
19 0
end_mutex_group
begin_mutex_group
bw
2
1 22
21 0
end_mutex_group
begin_mutex_group
bw
2
1 22
23 0
end_mutex_group
begin_mutex_group
bw
2
1 22
25 0
end_mutex_group
begin_mutex_group
bw
2
1 22
27 0
end_mutex_group
begin_mutex_group
bw
2
1 22
29 0
end_mutex_group
begin_mutex_group
bw
2
1 22
31 0
end_mutex_group
begin_mutex_group
bw
2
1 22
33 0
end_mutex_group
begin_mutex_group
bw
2
1 22
35 0
end_mutex_group
begin_mutex_group
bw
2
1 22
37 0
end_mutex_group
begin_mutex_group
bw
2
1 22
39 0
end_mutex_group
begin_mutex_group
bw
2
1 22
41 0
end_mutex_group
begin_mutex_group
bw
2
1 22
43 0
end_mutex_group
begin_mutex_group
bw
2
1 22
45 0
end_mutex_group
begin_mutex_group
bw
2
1 22
47 0
end_mutex_group
begin_mutex_group
bw
2
1 22
49 0
end_mutex_group
begin_mutex_group
bw
2
1 22
51 0
end_mutex_group
begin_mutex_group
bw
2
1 22
53 0
end_mutex_group
begin_mutex_group
bw
2
1 22
55 0
end_mutex_group
begin_mutex_group
bw
2
1 22
57 0
end_mutex_group
begin_mutex_group
bw
2
1 22
59 0
end_mutex_group
begin_mutex_group
bw
2
1 22
61 0
end_mutex_group
begin_mutex_group
bw
2
1 22
63 0
end_mutex_group
begin_mutex_group
bw
2
1 22
65 0
end_mutex_group
begin_mutex_group
bw
2
1 22
67 0
end_mutex_group
begin_mutex_group
bw
2
1 22
69 0
end_mutex_group
begin_mutex_group
bw
2
1 22
71 0
end_mutex_group
begin_mutex_group
bw
2
1 22
73 0
end_mutex_group
begin_mutex_group
bw
2
1 22
75 0
end_mutex_group
begin_mutex_group
bw
2
1 22
77 0
end_mutex_group
begin_mutex_group
bw
2
1 22
79 0
end_mutex_group
begin_mutex_group
bw
2
1 22
81 0
end_mutex_group
begin_mutex_group
bw
2
1 22
83 0
end_mutex_group
begin_mutex_group
bw
2
1 22
85 0
end_mutex_group
begin_mutex_group
bw
2
1 22
87 0
end_mutex_group
begin_mutex_group
bw
2
1 22
89 0
end_mutex_group
begin_mutex_group
bw
2
1 22
91 0
end_mutex_group
begin_mutex_group
bw
2
1 22
93 0
end_mutex_group
begin_mutex_group
bw
2
1 22
95 0
end_mutex_group
begin_mutex_group
bw
2
1 22
97 0
end_mutex_group
begin_mutex_group
bw
2
1 22
99 0
end_mutex_group
begin_mutex_group
bw
2
1 22
101 0
end_mutex_group
begin_mutex_group
bw
2
1 22
103 0
end_mutex_group
begin_mutex_group
bw
2
1 22
105 0
end_mutex_group
begin_mutex_group
bw
2
1 22
107 0
end_mutex_group
begin_mutex_group
bw
2
1 22
109 0
end_mutex_group
begin_mutex_group
bw
2
1 22
111 0
end_mutex_group
begin_mutex_group
bw
2
1 22
113 0
end_mutex_group
begin_mutex_group
bw
2
1 22
115 0
end_mutex_group
begin_mutex_group
bw
2
1 22
117 0
end_mutex_group
begin_mutex_group
bw
2
1 22
119 0
end_mutex_group
begin_mutex_group
bw
2
1 22
121 0
end_mutex_group
begin_mutex_group
bw
2
1 22
123 0
end_mutex_group
begin_mutex_group
bw
2
1 22
125 0
end_mutex_group
begin_mutex_group
bw
2
1 22
127 0
end_mutex_group
begin_mutex_group
bw
2
1 22
129 0
end_mutex_group
begin_mutex_group
bw
2
1 22
131 0
end_mutex_group
begin_mutex_group
bw
2
1 22
133 0
end_mutex_group
begin_mutex_group
bw
2
1 22
135 0
end_mutex_group
begin_mutex_group
bw
2
1 22
137 0
end_mutex_group
begin_mutex_group
bw
2
1 22
139 0
end_mutex_group
begin_mutex_group
bw
2
1 22
141 0
end_mutex_group
begin_mutex_group
bw
2
1 22
143 0
end_mutex_group
begin_mutex_group
bw
2
1 22
145 0
end_mutex_group
begin_mutex_group
bw
2
1 22
147 0
end_mutex_group
begin_mutex_group
bw
2
1 22
149 0
end_mutex_group
begin_mutex_group
bw
2
1 23
3 0
end_mutex_group
begin_mutex_group
bw
2
1 23
5 0
end_mutex_group
begin_mutex_group
bw
2
1 23
7 0
end_mutex_group
begin_mutex_group
bw
2
1 23
9 0
end_mutex_group
begin_mutex_group
bw
2
1 23
11 0
end_mutex_group
begin_mutex_group
bw
2
1 23
13 0
end_mutex_group
begin_mutex_group
bw
2
1 23
15 0
end_mutex_group
begin_mutex_group
bw
2
1 23
17 0
end_mutex_group
begin_mutex_group
bw
2
1 23
19 0
end_mutex_group
begin_mutex_group
bw
2
1 23
21 0
end_mutex_group
begin_mutex_group
bw
2
1 23
23 0
end_mutex_group
begin_mutex_group
bw
2
1 23
25 0
end_mutex_group
begin_mutex_group
bw
2
1 23
27 0
end_mutex_group
begin_mutex_group
bw
2
1 23
29 0
end_mutex_group
begin_mutex_group
bw
2
1 23
31 0
end_mutex_group
begin_mutex_group
bw
2
1 23
33 0
end_mutex_group
begin_mutex_group
bw
2
1 23
35 0
end_mutex_group
begin_mutex_group
bw
2
1 23
37 0
end_mutex_group
begin_mutex_group
bw
2
1 23
39 0
end_mutex_group
begin_mutex_group
bw
2
1 23
41 0
end_mutex_group
begin_mutex_group
bw
2
1 23
43 0
end_mutex_group
begin_mutex_group
bw
2
1 23
45 0
end_mutex_group
begin_mutex_group
bw
2
1 23
47 0
end_mutex_group
begin_mutex_group
bw
2
1 23
49 0
end_mutex_group
begin_mutex_group
bw
2
1 23
51 0
end_mutex_group
begin_mutex_group
bw
2
1 23
53 0
end_mutex_group
begin_mutex_group
bw
2
1 23
55 0
end_mutex_group
begin_mutex_group
bw
2
1 23
57 0
end_mutex_group
begin_mutex_group
bw
2
1 23
59 0
end_mutex_group
begin_mutex_group
bw
2
1 23
61 0
end_mutex_group
begin_mutex_group
bw
2
1 23
63 0
end_mutex_group
begin_mutex_group
bw
2
1 23
65 0
end_mutex_group
begin_mutex_group
bw
2
1 23
67 0
end_mutex_group
begin_mutex_group
bw
2
1 23
69 0
end_mutex_group
begin_mutex_group
bw
2
1 23
71 0
end_mutex_group
begin_mutex_group
bw
2
1 23
73 0
end_mutex_group
begin_mutex_group
bw
2
1 23
75 0
end_mutex_group
begin_mutex_group
bw
2
1 23
77 0
end_mutex_group
begin_mutex_group
bw
2
1 23
79 0
end_mutex_group
begin_mutex_group
bw
2
1 23
81 0
end_mutex_group
begin_mutex_group
bw
2
1 23
83 0
end_mutex_group
begin_mutex_group
bw
2
1 23
85 0
end_mutex_group
begin_mutex_group
bw
2
1 23
87 0
end_mutex_group
begin_mutex_group
bw
2
1 23
89 0
end_mutex_group
begin_mutex_group
bw
2
1 23
91 0
end_mutex_group
begin_mutex_group
bw
2
1 23
93 0
end_mutex_group
begin_mutex_group
bw
2
1 23
95 0
end_mutex_group
begin_mutex_group
bw
2
1 23
97 0
end_mutex_group
begin_mutex_group
bw
2
1 23
99 0
end_mutex_group
begin_mutex_group
bw
2
1 23
101 0
end_mutex_group
begin_mutex_group
bw
2
1 23
103 0
end_mutex_group
begin_mutex_group
bw
2
1 23
105 0
end_mutex_group
begin_mutex_group
bw
2
1 23
107 0
end_mutex_group
begin_mutex_group
bw
2
1 23
109 0
end_mutex_group
begin_mutex_group
bw
2
1 23
111 0
end_mutex_group
begin_mutex_group
bw
2
1 23
113 0
end_mutex_group
begin_mutex_group
bw
2
1 23
115 0
end_mutex_group
begin_mutex_group
bw
2
1 23
117 0
end_mutex_group
begin_mutex_group
bw
2
1 23
119 0
end_mutex_group
begin_mutex_group
bw
2
1 23
121 0
end_mutex_group
begin_mutex_group
bw
2
1 23
123 0
end_mutex_group
begin_mutex_group
bw
2
1 23
125 0
end_mutex_group
begin_mutex_group
bw
2
1 23
127 0
end_mutex_group
begin_mutex_group
bw
2
1 23
129 0
end_mutex_group
begin_mutex_group
bw
2
1 23
131 0
end_mutex_group
begin_mutex_group
bw
2
1 23
133 0
end_mutex_group
begin_mutex_group
bw
2
1 23
135 0
end_mutex_group
begin_mutex_group
bw
2
1 23
137 0
end_mutex_group
begin_mutex_group
bw
2
1 23
139 0
end_mutex_group
begin_mutex_group
bw
2
1 23
141 0
end_mutex_group
begin_mutex_group
bw
2
1 23
143 0
end_mutex_group
begin_mutex_group
bw
2
1 23
145 0
end_mutex_group
begin_mutex_group
bw
2
1 23
147 0
end_mutex_group
begin_mutex_group
bw
2
1 23
149 0
end_mutex_group
begin_mutex_group
bw
2
1 24
3 0
end_mutex_group
begin_mutex_group
bw
2
1 24
5 0
end_mutex_group
begin_mutex_group
bw
2
1 24
7 0
end_mutex_group
begin_mutex_group
bw
2
1 24
9 0
end_mutex_group
begin_mutex_group
bw
2
1 24
11 0
end_mutex_group
begin_mutex_group
bw
2
1 24
13 0
end_mutex_group
begin_mutex_group
bw
2
1 24
15 0
end_mutex_group
begin_mutex_group
bw
2
1 24
17 0
end_mutex_group
begin_mutex_group
bw
2
1 24
19 0
end_mutex_group
begin_mutex_group
bw
2
1 24
21 0
end_mutex_group
begin_mutex_group
bw
2
1 24
23 0
end_mutex_group
begin_mutex_group
bw
2
1 24
25 0
end_mutex_group
begin_mutex_group
bw
2
1 24
27 0
end_mutex_group
begin_mutex_group
bw
2
1 24
29 0
end_mutex_group
begin_mutex_group
bw
2
1 24
31 0
end_mutex_group
begin_mutex_group
bw
2
1 24
33 0
end_mutex_group
begin_mutex_group
bw
2
1 24
35 0
end_mutex_group
begin_mutex_group
bw
2
1 24
37 0
end_mutex_group
begin_mutex_group
bw
2
1 24
39 0
end_mutex_group
begin_mutex_group
bw
2
1 24
41 0
end_mutex_group
begin_mutex_group
bw
2
1 24
43 0
end_mutex_group
begin_mutex_group
bw
2
1 24
45 0
end_mutex_group
begin_mutex_group
bw
2
1 24
47 0
end_mutex_group
begin_mutex_group
bw
2
1 24
49 0
end_mutex_group
begin_mutex_group
bw
2
1 24
51 0
end_mutex_group
begin_mutex_group
bw
2
1 24
53 0
end_mutex_group
begin_mutex_group
bw
2
1 24
55 0
end_mutex_group
begin_mutex_group
bw
2
1 24
57 0
end_mutex_group
begin_mutex_group
bw
2
1 24
59 0
end_mutex_group
begin_mutex_group
bw
2
1 24
61 0
end_mutex_group
begin_mutex_group
bw
2
1 24
63 0
end_mutex_group
begin_mutex_group
bw
2
1 24
65 0
end_mutex_group
begin_mutex_group
bw
2
1 24
67 0
end_mutex_group
begin_mutex_group
bw
2
1 24
69 0
end_mutex_group
begin_mutex_group
bw
2
1 24
71 0
end_mutex_group
begin_mutex_group
bw
2
1 24
73 0
end_mutex_group
begin_mutex_group
bw
2
1 24
75 0
end_mutex_group
begin_mutex_group
bw
2
1 24
77 0
end_mutex_group
begin_mutex_group
bw
2
1 24
79 0
end_mutex_group
begin_mutex_group
bw
2
1 24
81 0
end_mutex_group
begin_mutex_group
bw
2
1 24
83 0
end_mutex_group
begin_mutex_group
bw
2
1 24
85 0
end_mutex_group
begin_mutex_group
bw
2
1 24
87 0
end_mutex_group
begin_mutex_group
bw
2
1 24
89 0
end_mutex_group
begin_mutex_group
bw
2
1 24
91 0
end_mutex_group
begin_mutex_group
bw
2
1 24
93 0
end_mutex_group
begin_mutex_group
bw
2
1 24
95 0
end_mutex_group
begin_mutex_group
bw
2
1 24
97 0
end_mutex_group
begin_mutex_group
bw
2
1 24
99 0
end_mutex_group
begin_mutex_group
bw
2
1 24
101 0
end_mutex_group
begin_mutex_group
bw
2
1 24
103 0
end_mutex_group
begin_mutex_group
bw
2
1 24
105 0
end_mutex_group
begin_mutex_group
bw
2
1 24
107 0
end_mutex_group
begin_mutex_group
bw
2
1 24
109 0
end_mutex_group
begin_mutex_group
bw
2
1 24
111 0
end_mutex_group
begin_mutex_group
bw
2
1 24
113 0
end_mutex_group
begin_mutex_group
bw
2
1 24
115 0
end_mutex_group
begin_mutex_group
bw
2
1 24
117 0
end_mutex_group
begin_mutex_group
bw
2
1 24
119 0
end_mutex_group
begin_mutex_group
bw
2
1 24
121 0
end_mutex_group
begin_mutex_group
bw
2
1 24
123 0
end_mutex_group
begin_mutex_group
bw
2
1 24
125 0
end_mutex_group
begin_mutex_group
bw
2
1 24
127 0
end_mutex_group
begin_mutex_group
bw
2
1 24
129 0
end_mutex_group
begin_mutex_group
bw
2
1 24
131 0
end_mutex_group
begin_mutex_group
bw
2
1 24
133 0
end_mutex_group
begin_mutex_group
bw
2
1 24
135 0
end_mutex_group
begin_mutex_group
bw
2
1 24
137 0
end_mutex_group
begin_mutex_group
bw
2
1 24
139 0
end_mutex_group
begin_mutex_group
bw
2
1 24
141 0
end_mutex_group
begin_mutex_group
bw
2
1 24
143 0
end_mutex_group
begin_mutex_group
bw
2
1 24
145 0
end_mutex_group
begin_mutex_group
bw
2
1 24
147 0
end_mutex_group
begin_mutex_group
bw
2
1 24
149 0
end_mutex_group
begin_mutex_group
bw
2
1 25
3 0
end_mutex_group
begin_mutex_group
bw
2
1 25
5 0
end_mutex_group
begin_mutex_group
bw
2
1 25
7 0
end_mutex_group
begin_mutex_group
bw
2
1 25
9 0
end_mutex_group
begin_mutex_group
bw
2
1 25
11 0
end_mutex_group
begin_mutex_group
bw
2
1 25
13 0
end_mutex_group
begin_mutex_group
bw
2
1 25
15 0
end_mutex_group
begin_mutex_group
bw
2
1 25
17 0
end_mutex_group
begin_mutex_group
bw
2
1 25
19 0
end_mutex_group
begin_mutex_group
bw
2
1 25
21 0
end_mutex_group
begin_mutex_group
bw
2
1 25
23 0
end_mutex_group
begin_mutex_group
bw
2
1 25
25 0
end_mutex_group
begin_mutex_group
bw
2
1 25
27 0
end_mutex_group
begin_mutex_group
bw
2
1 25
29 0
end_mutex_group
begin_mutex_group
bw
2
1 25
31 0
end_mutex_group
begin_mutex_group
bw
2
1 25
33 0
end_mutex_group
begin_mutex_group
bw
2
1 25
35 0
end_mutex_group
begin_mutex_group
bw
2
1 25
37 0
end_mutex_group
begin_mutex_group
bw
2
1 25
39 0
end_mutex_group
begin_mutex_group
bw
2
1 25
41 0
end_mutex_group
begin_mutex_group
bw
2
1 25
43 0
end_mutex_group
begin_mutex_group
bw
2
1 25
45 0
end_mutex_group
begin_mutex_group
bw
2
1 25
47 0
end_mutex_group
begin_mutex_group
bw
2
1 25
49 0
end_mutex_group
begin_mutex_group
bw
2
1 25
51 0
end_mutex_group
begin_mutex_group
bw
2
1 25
53 0
end_mutex_group
begin_mutex_group
bw
2
1 25
55 0
end_mutex_group
begin_mutex_group
bw
2
1 25
57 0
end_mutex_group
begin_mutex_group
bw
2
1 25
59 0
end_mutex_group
begin_mutex_group
bw
2
1 25
61 0
end_mutex_group
begin_mutex_group
bw
2
1 25
63 0
end_mutex_group
begin_mutex_group
bw
2
1 25
65 0
end_mutex_group
begin_mutex_group
bw
2
1 25
67 0
end_mutex_group
begin_mutex_group
bw
2
1 25
69 0
end_mutex_group
begin_mutex_group
bw
2
1 25
71 0
end_mutex_group
begin_mutex_group
bw
2
1 25
73 0
end_mutex_group
begin_mutex_group
bw
2
1 25
75 0
end_mutex_group
begin_mutex_group
bw
2
1 25
77 0
end_mutex_group
begin_mutex_group
bw
2
1 25
79 0
end_mutex_group
begin_mutex_group
bw
2
1 25
81 0
end_mutex_group
begin_mutex_group
bw
2
1 25
83 0
end_mutex_group
begin_mutex_group
bw
2
1 25
85 0
end_mutex_group
begin_mutex_group
bw
2
1 25
87 0
end_mutex_group
begin_mutex_group
bw
2
1 25
89 0
end_mutex_group
begin_mutex_group
bw
2
1 25
91 0
end_mutex_group
begin_mutex_group
bw
2
1 25
93 0
end_mutex_group
begin_mutex_group
bw
2
1 25
95 0
end_mutex_group
begin_mutex_group
bw
2
1 25
97 0
end_mutex_group
begin_mutex_group
bw
2
1 25
99 0
end_mutex_group
begin_mutex_group
bw
2
1 25
101 0
end_mutex_group
begin_mutex_group
bw
2
1 25
103 0
end_mutex_group
begin_mutex_group
bw
2
1 25
105 0
end_mutex_group
begin_mutex_group
bw
2
1 25
107 0
end_mutex_group
begin_mutex_group
bw
2
1 25
109 0
end_mutex_group
begin_mutex_group
bw
2
1 25
111 0
end_mutex_group
begin_mutex_group
bw
2
1 25
113 0
end_mutex_group
begin_mutex_group
bw
2
1 25
115 0
end_mutex_group
begin_mutex_group
bw
2
1 25
117 0
end_mutex_group
begin_mutex_group
bw
2
1 25
119 0
end_mutex_group
begin_mutex_group
bw
2
1 25
121 0
end_mutex_group
begin_mutex_group
bw
2
1 25
123 0
end_mutex_group
begin_mutex_group
bw
2
1 25
125 0
end_mutex_group
begin_mutex_group
bw
2
1 25
127 0
end_mutex_group
begin_mutex_group
bw
2
1 25
129 0
end_mutex_group
begin_mutex_group
bw
2
1 25
131 0
end_mutex_group
begin_mutex_group
bw
2
1 25
133 0
end_mutex_group
begin_mutex_group
bw
2
1 25
135 0
end_mutex_group
begin_mutex_group
bw
2
1 25
137 0
end_mutex_group
begin_mutex_group
bw
2
1 25
139 0
end_mutex_group
begin_mutex_group
bw
2
1 25
141 0
end_mutex_group
begin_mutex_group
bw
2
1 25
143 0
end_mutex_group
begin_mutex_group
bw
2
1 25
145 0
end_mutex_group
begin_mutex_group
bw
2
1 25
147 0
end_mutex_group
begin_mutex_group
bw
2
1 25
149 0
end_mutex_group
begin_mutex_group
bw
2
1 26
3 0
end_mutex_group
begin_mutex_group
bw
2
1 26
5 0
end_mutex_group
begin_mutex_group
bw
2
1 26
7 0
end_mutex_group
begin_mutex_group
bw
2
1 26
9 0
end_mutex_group
begin_mutex_group
bw
2
1 26
11 0
end_mutex_group
begin_mutex_group
bw
2
1 26
13 0
end_mutex_group
begin_mutex_group
bw
2
1 26
15 0
end_mutex_group
begin_mutex_group
bw
2
1 26
17 0
end_mutex_group
begin_mutex_group
bw
2
1 26
19 0
end_mutex_group
begin_mutex_group
bw
2
1 26
21 0
end_mutex_group
begin_mutex_group
bw
2
1 26
23 0
end_mutex_group
begin_mutex_group
bw
2
1 26
25 0
end_mutex_group
begin_mutex_group
bw
2
1 26
27 0
end_mutex_group
begin_mutex_group
bw
2
1 26
29 0
end_mutex_group
begin_mutex_group
bw
2
1 26
31 0
end_mutex_group
begin_mutex_group
bw
2
1 26
33 0
end_mutex_group
begin_mutex_group
bw
2
1 26
35 0
end_mutex_group
begin_mutex_group
bw
2
1 26
37 0
end_mutex_group
begin_mutex_group
bw
2
1 26
39 0
end_mutex_group
begin_mutex_group
bw
2
1 26
41 0
end_mutex_group
begin_mutex_group
bw
2
1 26
43 0
end_mutex_group
begin_mutex_group
bw
2
1 26
45 0
end_mutex_group
begin_mutex_group
bw
2
1 26
47 0
end_mutex_group
begin_mutex_group
bw
2
1 26
49 0
end_mutex_group
begin_mutex_group
bw
2
1 26
51 0
end_mutex_group
begin_mutex_group
bw
2
1 26
53 0
end_mutex_group
begin_mutex_group
bw
2
1 26
55 0
end_mutex_group
begin_mutex_group
bw
2
1 26
57 0
end_mutex_group
begin_mutex_group
bw
2
1 26
59 0
end_mutex_group
begin_mutex_group
bw
2
1 26
61 0
end_mutex_group
begin_mutex_group
bw
2
1 26
63 0
end_mutex_group
begin_mutex_group
bw
2
1 26
65 0
end_mutex_group
begin_mutex_group
bw
2
1 26
67 0
end_mutex_group
begin_mutex_group
bw
2
1 26
69 0
end_mutex_group
begin_mutex_group
bw
2
1 26
71 0
end_mutex_group
begin_mutex_group
bw
2
1 26
73 0
end_mutex_group
begin_mutex_group
bw
2
1 26
75 0
end_mutex_group
begin_mutex_group
bw
2
1 26
77 0
end_mutex_group
begin_mutex_group
bw
2
1 26
79 0
end_mutex_group
begin_mutex_group
bw
2
1 26
81 0
end_mutex_group
begin_mutex_group
bw
2
1 26
83 0
end_mutex_group
begin_mutex_group
bw
2
1 26
85 0
end_mutex_group
begin_mutex_group
bw
2
1 26
87 0
end_mutex_group
begin_mutex_group
bw
2
1 26
89 0
end_mutex_group
begin_mutex_group
bw
2
1 26
91 0
end_mutex_group
begin_mutex_group
bw
2
1 26
93 0
end_mutex_group
begin_mutex_group
bw
2
1 26
95 0
end_mutex_group
begin_mutex_group
bw
2
1 26
97 0
end_mutex_group
begin_mutex_group
bw
2
1 26
99 0
end_mutex_group
begin_mutex_group
bw
2
1 26
101 0
end_mutex_group
begin_mutex_group
bw
2
1 26
103 0
end_mutex_group
begin_mutex_group
bw
2
1 26
105 0
end_mutex_group
begin_mutex_group
bw
2
1 26
107 0
end_mutex_group
begin_mutex_group
bw
2
1 26
109 0
end_mutex_group
begin_mutex_group
bw
2
1 26
111 0
end_mutex_group
begin_mutex_group
bw
2
1 26
113 0
end_mutex_group
begin_mutex_group
bw
2
1 26
115 0
end_mutex_group
begin_mutex_group
bw
2
1 26
117 0
end_mutex_group
begin_mutex_group
bw
2
1 26
119 0
end_mutex_group
begin_mutex_group
bw
2
1 26
121 0
end_mutex_group
begin_mutex_group
bw
2
1 26
123 0
end_mutex_group
begin_mutex_group
bw
2
1 26
125 0
end_mutex_group
begin_mutex_group
bw
2
1 26
127 0
end_mutex_group
begin_mutex_group
bw
2
1 26
129 0
end_mutex_group
begin_mutex_group
bw
2
1 26
131 0
end_mutex_group
begin_mutex_group
bw
2
1 26
133 0
end_mutex_group
begin_mutex_group
bw
2
1 26
135 0
end_mutex_group
begin_mutex_group
bw
2
1 26
137 0
end_mutex_group
begin_mutex_group
bw
2
1 26
139 0
end_mutex_group
begin_mutex_group
bw
2
1 26
141 0
end_mutex_group
begin_mutex_group
bw
2
1 26
143 0
end_mutex_group
begin_mutex_group
bw
2
1 26
145 0
end_mutex_group
begin_mutex_group
bw
2
1 26
147 0
end_mutex_group
begin_mutex_group
bw
2
1 26
149 0
end_mutex_group
begin_mutex_group
bw
2
1 27
3 0
end_mutex_group
begin_mutex_group
bw
2
1 27
5 0
end_mutex_group
begin_mutex_group
bw
2
1 27
7 0
end_mutex_group
begin_mutex_group
bw
2
1 27
9 0
end_mutex_group
begin_mutex_group
bw
2
1 27
11 0
end_mutex_group
begin_mutex_group
bw
2
1 27
13 0
end_mutex_group
begin_mutex_group
bw
2
1 27
15 0
end_mutex_group
begin_mutex_group
bw
2
1 27
17 0
end_mutex_group
begin_mutex_group
bw
2
1 27
19 0
end_mutex_group
begin_mutex_group
bw
2
1 27
21 0
end_mutex_group
begin_mutex_group
bw
2
1 27
23 0
end_mutex_group
begin_mutex_group
bw
2
1 27
25 0
end_mutex_group
begin_mutex_group
bw
2
1 27
27 0
end_mutex_group
begin_mutex_group
bw
2
1 27
29 0
end_mutex_group
begin_mutex_group
bw
2
1 27
31 0
end_mutex_group
begin_mutex_group
bw
2
1 27
33 0
end_mutex_group
begin_mutex_group
bw
2
1 27
35 0
end_mutex_group
begin_mutex_group
bw
2
1 27
37 0
end_mutex_group
begin_mutex_group
bw
2
1 27
39 0
end_mutex_group
begin_mutex_group
bw
2
1 27
41 0
end_mutex_group
begin_mutex_group
bw
2
1 27
43 0
end_mutex_group
begin_mutex_group
bw
2
1 27
45 0
end_mutex_group
begin_mutex_group
bw
2
1 27
47 0
end_mutex_group
begin_mutex_group
bw
2
1 27
49 0
end_mutex_group
begin_mutex_group
bw
2
1 27
51 0
end_mutex_group
begin_mutex_group
bw
2
1 27
53 0
end_mutex_group
begin_mutex_group
bw
2
1 27
55 0
end_mutex_group
begin_mutex_group
bw
2
1 27
57 0
end_mutex_group
begin_mutex_group
bw
2
1 27
59 0
end_mutex_group
begin_mutex_group
bw
2
1 27
61 0
end_mutex_group
begin_mutex_group
bw
2
1 27
63 0
end_mutex_group
begin_mutex_group
bw
2
1 27
65 0
end_mutex_group
begin_mutex_group
bw
2
1 27
67 0
end_mutex_group
begin_mutex_group
bw
2
1 27
69 0
end_mutex_group
begin_mutex_group
bw
2
1 27
71 0
end_mutex_group
begin_mutex_group
bw
2
1 27
73 0
end_mutex_group
begin_mutex_group
bw
2
1 27
75 0
end_mutex_group
begin_mutex_group
bw
2
1 27
77 0
end_mutex_group
begin_mutex_group
bw
2
1 27
79 0
end_mutex_group
begin_mutex_group
bw
2
1 27
81 0
end_mutex_group
begin_mutex_group
bw
2
1 27
83 0
end_mutex_group
begin_mutex_group
bw
2
1 27
85 0
end_mutex_group
begin_mutex_group
bw
2
1 27
87 0
end_mutex_group
begin_mutex_group
bw
2
1 27
89 0
end_mutex_group
begin_mutex_group
bw
2
1 27
91 0
end_mutex_group
begin_mutex_group
bw
2
1 27
93 0
end_mutex_group
begin_mutex_group
bw
2
1 27
95 0
end_mutex_group
begin_mutex_group
bw
2
1 27
97 0
end_mutex_group
begin_mutex_group
bw
2
1 27
99 0
end_mutex_group
begin_mutex_group
bw
2
1 27
101 0
end_mutex_group
begin_mutex_group
bw
2
1 27
103 0
end_mutex_group
begin_mutex_group
bw
2
1 27
105 0
end_mutex_group
begin_mutex_group
bw
2
1 27
107 0
end_mutex_group
begin_mutex_group
bw
2
1 27
109 0
end_mutex_group
begin_mutex_group
bw
2
1 27
111 0
end_mutex_group
begin_mutex_group
bw
2
1 27
113 0
end_mutex_group
begin_mutex_group
bw
2
1 27
115 0
end_mutex_group
begin_mutex_group
bw
2
1 27
117 0
end_mutex_group
begin_mutex_group
bw
2
1 27
119 0
end_mutex_group
begin_mutex_group
bw
2
1 27
121 0
end_mutex_group
begin_mutex_group
bw
2
1 27
123 0
end_mutex_group
begin_mutex_group
bw
2
1 27
125 0
end_mutex_group
begin_mutex_group
bw
2
1 27
127 0
end_mutex_group
begin_mutex_group
bw
2
1 27
129 0
end_mutex_group
begin_mutex_group
bw
2
1 27
131 0
end_mutex_group
begin_mutex_group
bw
2
1 27
133 0
end_mutex_group
begin_mutex_group
bw
2
1 27
135 0
end_mutex_group
begin_mutex_group
bw
2
1 27
137 0
end_mutex_group
begin_mutex_group
bw
2
1 27
139 0
end_mutex_group
begin_mutex_group
bw
2
1 27
141 0
end_mutex_group
begin_mutex_group
bw
2
1 27
143 0
end_mutex_group
begin_mutex_group
bw
2
1 27
145 0
end_mutex_group
begin_mutex_group
bw
2
1 27
147 0
end_mutex_group
begin_mutex_group
bw
2
1 27
149 0
end_mutex_group
begin_mutex_group
bw
2
1 28
3 0
end_mutex_group
begin_mutex_group
bw
2
1 28
5 0
end_mutex_group
begin_mutex_group
bw
2
1 28
7 0
end_mutex_group
begin_mutex_group
bw
2
1 28
9 0
end_mutex_group
begin_mutex_group
bw
2
1 28
11 0
end_mutex_group
begin_mutex_group
bw
2
1 28
13 0
end_mutex_group
begin_mutex_group
bw
2
1 28
15 0
end_mutex_group
begin_mutex_group
bw
2
1 28
17 0
end_mutex_group
begin_mutex_group
bw
2
1 28
19 0
end_mutex_group
begin_mutex_group
bw
2
1 28
21 0
end_mutex_group
begin_mutex_group
bw
2
1 28
23 0
end_mutex_group
begin_mutex_group
bw
2
1 28
25 0
end_mutex_group
begin_mutex_group
bw
2
1 28
27 0
end_mutex_group
begin_mutex_group
bw
2
1 28
29 0
end_mutex_group
begin_mutex_group
bw
2
1 28
31 0
end_mutex_group
begin_mutex_group
bw
2
1 28
33 0
end_mutex_group
begin_mutex_group
bw
2
1 28
35 0
end_mutex_group
begin_mutex_group
bw
2
1 28
37 0
end_mutex_group
begin_mutex_group
bw
2
1 28
39 0
end_mutex_group
begin_mutex_group
bw
2
1 28
41 0
end_mutex_group
begin_mutex_group
bw
2
1 28
43 0
end_mutex_group
begin_mutex_group
bw
2
1 28
45 0
end_mutex_group
begin_mutex_group
bw
2
1 28
47 0
end_mutex_group
begin_mutex_group
bw
2
1 28
49 0
end_mutex_group
begin_mutex_group
bw
2
1 28
51 0
end_mutex_group
begin_mutex_group
bw
2
1 28
53 0
end_mutex_group
begin_mutex_group
bw
2
1 28
55 0
end_mutex_group
begin_mutex_group
bw
2
1 28
57 0
end_mutex_group
begin_mutex_group
bw
2
1 28
59 0
end_mutex_group
begin_mutex_group
bw
2
1 28
61 0
end_mutex_group
begin_mutex_group
bw
2
1 28
63 0
end_mutex_group
begin_mutex_group
bw
2
1 28
65 0
end_mutex_group
begin_mutex_group
bw
2
1 28
67 0
end_mutex_group
begin_mutex_group
bw
2
1 28
69 0
end_mutex_group
begin_mutex_group
bw
2
1 28
71 0
end_mutex_group
begin_mutex_group
bw
2
1 28
73 0
end_mutex_group
begin_mutex_group
bw
2
1 28
75 0
end_mutex_group
begin_mutex_group
bw
2
1 28
77 0
end_mutex_group
begin_mutex_group
bw
2
1 28
79 0
end_mutex_group
begin_mutex_group
bw
2
1 28
81 0
end_mutex_group
begin_mutex_group
bw
2
1 28
83 0
end_mutex_group
begin_mutex_group
bw
2
1 28
85 0
end_mutex_group
begin_mutex_group
bw
2
1 28
87 0
end_mutex_group
begin_mutex_group
bw
2
1 28
89 0
end_mutex_group
begin_mutex_group
bw
2
1 28
91 0
end_mutex_group
begin_mutex_group
bw
2
1 28
93 0
end_mutex_group
begin_mutex_group
bw
2
1 28
95 0
end_mutex_group
begin_mutex_group
bw
2
1 28
97 0
end_mutex_group
begin_mutex_group
bw
2
1 28
99 0
end_mutex_group
begin_mutex_group
bw
2
1 28
101 0
end_mutex_group
begin_mutex_group
bw
2
1 28
103 0
end_mutex_group
begin_mutex_group
bw
2
1 28
105 0
end_mutex_group
begin_mutex_group
bw
2
1 28
107 0
end_mutex_group
begin_mutex_group
bw
2
1 28
109 0
end_mutex_group
begin_mutex_group
bw
2
1 28
111 0
end_mutex_group
begin_mutex_group
bw
2
1 28
113 0
end_mutex_group
begin_mutex_group
bw
2
1 28
115 0
end_mutex_group
begin_mutex_group
bw
2
1 28
117 0
end_mutex_group
begin_mutex_group
bw
2
1 28
119 0
end_mutex_group
begin_mutex_group
bw
2
1 28
121 0
end_mutex_group
begin_mutex_group
bw
2
1 28
123 0
end_mutex_group
begin_mutex_group
bw
2
1 28
125 0
end_mutex_group
begin_mutex_group
bw
2
1 28
127 0
end_mutex_group
begin_mutex_group
bw
2
1 28
129 0
end_mutex_group
begin_mutex_group
bw
2
1 28
131 0
end_mutex_group
begin_mutex_group
bw
2
1 28
133 0
end_mutex_group
begin_mutex_group
bw
2
1 28
135 0
end_mutex_group
begin_mutex_group
bw
2
1 28
137 0
end_mutex_group
begin_mutex_group
bw
2
1 28
139 0
end_mutex_group
begin_mutex_group
bw
2
1 28
141 0
end_mutex_group
begin_mutex_group
bw
2
1 28
143 0
end_mutex_group
begin_mutex_group
bw
2
1 28
145 0
end_mutex_group
begin_mutex_group
bw
2
1 28
147 0
end_mutex_group
begin_mutex_group
bw
2
1 28
149 0
end_mutex_group
begin_mutex_group
bw
2
1 29
3 0
end_mutex_group
begin_mutex_group
bw
2
1 29
5 0
end_mutex_group
begin_mutex_group
bw
2
1 29
7 0
end_mutex_group
begin_mutex_group
bw
2
1 29
9 0
end_mutex_group
begin_mutex_group
bw
2
1 29
11 0
end_mutex_group
begin_mutex_group
bw
2
1 29
13 0
end_mutex_group
begin_mutex_group
bw
2
1 29
15 0
end_mutex_group
begin_mutex_group
bw
2
1 29
17 0
end_mutex_group
begin_mutex_group
bw
2
1 29
19 0
end_mutex_group
begin_mutex_group
bw
2
1 29
21 0
end_mutex_group
begin_mutex_group
bw
2
1 29
23 0
end_mutex_group
begin_mutex_group
bw
2
1 29
25 0
end_mutex_group
begin_mutex_group
bw
2
1 29
27 0
end_mutex_group
begin_mutex_group
bw
2
1 29
29 0
end_mutex_group
begin_mutex_group
bw
2
1 29
31 0
end_mutex_group
begin_mutex_group
bw
2
1 29
33 0
end_mutex_group
begin_mutex_group
bw
2
1 29
35 0
end_mutex_group
begin_mutex_group
bw
2
1 29
37 0
end_mutex_group
begin_mutex_group
bw
2
1 29
39 0
end_mutex_group
begin_mutex_group
bw
2
1 29
41 0
end_mutex_group
begin_mutex_group
bw
2
1 29
43 0
end_mutex_group
begin_mutex_group
bw
2
1 29
45 0
end_mutex_group
begin_mutex_group
bw
2
1 29
47 0
end_mutex_group
begin_mutex_group
bw
2
1 29
49 0
end_mutex_group
begin_mutex_group
bw
2
1 29
51 0
end_mutex_group
begin_mutex_group
bw
2
1 29
53 0
end_mutex_group
begin_mutex_group
bw
2
1 29
55 0
end_mutex_group
begin_mutex_group
bw
2
1 29
57 0
end_mutex_group
begin_mutex_group
bw
2
1 29
59 0
end_mutex_group
begin_mutex_group
bw
2
1 29
61 0
end_mutex_group
begin_mutex_group
bw
2
1 29
63 0
end_mutex_group
begin_mutex_group
bw
2
1 29
65 0
end_mutex_group
begin_mutex_group
bw
2
1 29
67 0
end_mutex_group
begin_mutex_group
bw
2
1 29
69 0
end_mutex_group
begin_mutex_group
bw
2
1 29
71 0
end_mutex_group
begin_mutex_group
bw
2
1 29
73 0
end_mutex_group
begin_mutex_group
bw
2
1 29
75 0
end_mutex_group
begin_mutex_group
bw
2
1 29
77 0
end_mutex_group
begin_mutex_group
bw
2
1 29
79 0
end_mutex_group
begin_mutex_group
bw
2
1 29
81 0
end_mutex_group
begin_mutex_group
bw
2
1 29
83 0
end_mutex_group
begin_mutex_group
bw
2
1 29
85 0
end_mutex_group
begin_mutex_group
bw
2
1 29
87 0
end_mutex_group
begin_mutex_group
bw
2
1 29
89 0
end_mutex_group
begin_mutex_group
bw
2
1 29
91 0
end_mutex_group
begin_mutex_group
bw
2
1 29
93 0
end_mutex_group
begin_mutex_group
bw
2
1 29
95 0
end_mutex_group
begin_mutex_group
bw
2
1 29
97 0
end_mutex_group
begin_mutex_group
bw
2
1 29
99 0
end_mutex_group
begin_mutex_group
bw
2
1 29
101 0
end_mutex_group
begin_mutex_group
bw
2
1 29
103 0
end_mutex_group
begin_mutex_group
bw
2
1 29
105 0
end_mutex_group
begin_mutex_group
bw
2
1 29
107 0
end_mutex_group
begin_mutex_group
bw
2
1 29
109 0
end_mutex_group
begin_mutex_group
bw
2
1 29
111 0
end_mutex_group
begin_mutex_group
bw
2
1 29
113 0
end_mutex_group
begin_mutex_group
bw
2
1 29
115 0
end_mutex_group
begin_mutex_group
bw
2
1 29
117 0
end_mutex_group
begin_mutex_group
bw
2
1 29
119 0
end_mutex_group
begin_mutex_group
bw
2
1 29
121 0
end_mutex_group
begin_mutex_group
bw
2
1 29
123 0
end_mutex_group
begin_mutex_group
bw
2
1 29
125 0
end_mutex_group
begin_mutex_group
bw
2
1 29
127 0
end_mutex_group
begin_mutex_group
bw
2
1 29
129 0
end_mutex_group
begin_mutex_group
bw
2
1 29
131 0
end_mutex_group
begin_mutex_group
bw
2
1 29
133 0
end_mutex_group
begin_mutex_group
bw
2
1 29
135 0
end_mutex_group
begin_mutex_group
bw
2
1 29
137 0
end_mutex_group
begin_mutex_group
bw
2
1 29
139 0
end_mutex_group
begin_mutex_group
bw
2
1 29
141 0
end_mutex_group
begin_mutex_group
bw
2
1 29
143 0
end_mutex_group
begin_mutex_group
bw
2
1 29
145 0
end_mutex_group
begin_mutex_group
bw
2
1 29
147 0
end_mutex_group
begin_mutex_group
bw
2
1 29
149 0
end_mutex_group
begin_mutex_group
bw
2
1 30
3 0
end_mutex_group
begin_mutex_group
bw
2
1 30
5 0
end_mutex_group
begin_mutex_group
bw
2
1 30
7 0
end_mutex_group
begin_mutex_group
bw
2
1 30
9 0
end_mutex_group
begin_mutex_group
bw
2
1 30
11 0
end_mutex_group
begin_mutex_group
bw
2
1 30
13 0
end_mutex_group
begin_mutex_group
bw
2
1 30
15 0
end_mutex_group
begin_mutex_group
bw
2
1 30
17 0
end_mutex_group
begin_mutex_group
bw
2
1 30
19 0
end_mutex_group
begin_mutex_group
bw
2
1 30
21 0
end_mutex_group
begin_mutex_group
bw
2
1 30
23 0
end_mutex_group
begin_mutex_group
bw
2
1 30
25 0
end_mutex_group
begin_mutex_group
bw
2
1 30
27 0
end_mutex_group
begin_mutex_group
bw
2
1 30
29 0
end_mutex_group
begin_mutex_group
bw
2
1 30
31 0
end_mutex_group
begin_mutex_group
bw
2
1 30
33 0
end_mutex_group
begin_mutex_group
bw
2
1 30
35 0
end_mutex_group
begin_mutex_group
bw
2
1 30
37 0
end_mutex_group
begin_mutex_group
bw
2
1 30
39 0
end_mutex_group
begin_mutex_group
bw
2
1 30
41 0
end_mutex_group
begin_mutex_group
bw
2
1 30
43 0
end_mutex_group
begin_mutex_group
bw
2
1 30
45 0
end_mutex_group
begin_mutex_group
bw
2
1 30
47 0
end_mutex_group
begin_mutex_group
bw
2
1 30
49 0
end_mutex_group
begin_mutex_group
bw
2
1 30
51 0
end_mutex_group
begin_mutex_group
bw
2
1 30
53 0
end_mutex_group
begin_mutex_group
bw
2
1 30
55 0
end_mutex_group
begin_mutex_group
bw
2
1 30
57 0
end_mutex_group
begin_mutex_group
bw
2
1 30
59 0
end_mutex_group
begin_mutex_group
bw
2
1 30
61 0
end_mutex_group
begin_mutex_group
bw
2
1 30
63 0
end_mutex_group
begin_mutex_group
bw
2
1 30
65 0
end_mutex_group
begin_mutex_group
bw
2
1 30
67 0
end_mutex_group
begin_mutex_group
bw
2
1 30
69 0
end_mutex_group
begin_mutex_group
bw
2
1 30
71 0
end_mutex_group
begin_mutex_group
bw
2
1 30
73 0
end_mutex_group
begin_mutex_group
bw
2
1 30
75 0
end_mutex_group
begin_mutex_group
bw
2
1 30
77 0
end_mutex_group
begin_mutex_group
bw
2
1 30
79 0
end_mutex_group
begin_mutex_group
bw
2
1 30
81 0
end_mutex_group
begin_mutex_group
bw
2
1 30
83 0
end_mutex_group
begin_mutex_group
bw
2
1 30
85 0
end_mutex_group
begin_mutex_group
bw
2
1 30
87 0
end_mutex_group
begin_mutex_group
bw
2
1 30
89 0
end_mutex_group
begin_mutex_group
bw
2
1 30
91 0
end_mutex_group
begin_mutex_group
bw
2
1 30
93 0
end_mutex_group
begin_mutex_group
bw
2
1 30
95 0
end_mutex_group
begin_mutex_group
bw
2
1 30
97 0
end_mutex_group
begin_mutex_group
bw
2
1 30
99 0
end_mutex_group
begin_mutex_group
bw
2
1 30
101 0
end_mutex_group
begin_mutex_group
bw
2
1 30
103 0
end_mutex_group
begin_mutex_group
bw
2
1 30
105 0
end_mutex_group
begin_mutex_group
bw
2
1 30
107 0
end_mutex_group
begin_mutex_group
bw
2
1 30
109 0
end_mutex_group
begin_mutex_group
bw
2
1 30
111 0
end_mutex_group
begin_mutex_group
bw
2
1 30
113 0
end_mutex_group
begin_mutex_group
bw
2
1 30
115 0
end_mutex_group
begin_mutex_group
bw
2
1 30
117 0
end_mutex_group
begin_mutex_group
bw
2
1 30
119 0
end_mutex_group
begin_mutex_group
bw
2
1 30
121 0
end_mutex_group
begin_mutex_group
bw
2
1 30
123 0
end_mutex_group
begin_mutex_group
bw
2
1 30
125 0
end_mutex_group
begin_mutex_group
bw
2
1 30
127 0
end_mutex_group
begin_mutex_group
bw
2
1 30
129 0
end_mutex_group
begin_mutex_group
bw
2
1 30
131 0
end_mutex_group
begin_mutex_group
bw
2
1 30
133 0
end_mutex_group
begin_mutex_group
bw
2
1 30
135 0
end_mutex_group
begin_mutex_group
bw
2
1 30
137 0
end_mutex_group
begin_mutex_group
bw
2
1 30
139 0
end_mutex_group
begin_mutex_group
bw
2
1 30
141 0
end_mutex_group
begin_mutex_group
bw
2
1 30
143 0
end_mutex_group
begin_mutex_group
bw
2
1 30
145 0
end_mutex_group
begin_mutex_group
bw
2
1 30
147 0
end_mutex_group
begin_mutex_group
bw
2
1 30
149 0
end_mutex_group
begin_mutex_group
bw
2
1 31
3 0
end_mutex_group
begin_mutex_group
bw
2
1 31
5 0
end_mutex_group
begin_mutex_group
bw
2
1 31
7 0
end_mutex_group
begin_mutex_group
bw
2
1 31
9 0
end_mutex_group
begin_mutex_group
bw
2
1 31
11 0
end_mutex_group
begin_mutex_group
bw
2
1 31
13 0
end_mutex_group
begin_mutex_group
bw
2
1 31
15 0
end_mutex_group
begin_mutex_group
bw
2
1 31
17 0
end_mutex_group
begin_mutex_group
bw
2
1 31
19 0
end_mutex_group
begin_mutex_group
bw
2
1 31
21 0
end_mutex_group
begin_mutex_group
bw
2
1 31
23 0
end_mutex_group
begin_mutex_group
bw
2
1 31
25 0
end_mutex_group
begin_mutex_group
bw
2
1 31
27 0
end_mutex_group
begin_mutex_group
bw
2
1 31
29 0
end_mutex_group
begin_mutex_group
bw
2
1 31
31 0
end_mutex_group
begin_mutex_group
bw
2
1 31
33 0
end_mutex_group
begin_mutex_group
bw
2
1 31
35 0
end_mutex_group
begin_mutex_group
bw
2
1 31
37 0
end_mutex_group
begin_mutex_group
bw
2
1 31
39 0
end_mutex_group
begin_mutex_group
bw
2
1 31
41 0
end_mutex_group
begin_mutex_group
bw
2
1 31
43 0
end_mutex_group
begin_mutex_group
bw
2
1 31
45 0
end_mutex_group
begin_mutex_group
bw
2
1 31
47 0
end_mutex_group
begin_mutex_group
bw
2
1 31
49 0
end_mutex_group
begin_mutex_group
bw
2
1 31
51 0
end_mutex_group
begin_mutex_group
bw
2
1 31
53 0
end_mutex_group
begin_mutex_group
bw
2
1 31
55 0
end_mutex_group
begin_mutex_group
bw
2
1 31
57 0
end_mutex_group
begin_mutex_group
bw
2
1 31
59 0
end_mutex_group
begin_mutex_group
bw
2
1 31
61 0
end_mutex_group
begin_mutex_group
bw
2
1 31
63 0
end_mutex_group
begin_mutex_group
bw
2
1 31
65 0
end_mutex_group
begin_mutex_group
bw
2
1 31
67 0
end_mutex_group
begin_mutex_group
bw
2
1 31
69 0
end_mutex_group
begin_mutex_group
bw
2
1 31
71 0
end_mutex_group
begin_mutex_group
bw
2
1 31
73 0
end_mutex_group
begin_mutex_group
bw
2
1 31
75 0
end_mutex_group
begin_mutex_group
bw
2
1 31
77 0
end_mutex_group
begin_mutex_group
bw
2
1 31
79 0
end_mutex_group
begin_mutex_group
bw
2
1 31
81 0
end_mutex_group
begin_mutex_group
bw
2
1 31
83 0
end_mutex_group
begin_mutex_group
bw
2
1 31
85 0
end_mutex_group
begin_mutex_group
bw
2
1 31
87 0
end_mutex_group
begin_mutex_group
bw
2
1 31
89 0
end_mutex_group
begin_mutex_group
bw
2
1 31
91 0
end_mutex_group
begin_mutex_group
bw
2
1 31
93 0
end_mutex_group
begin_mutex_group
bw
2
1 31
95 0
end_mutex_group
begin_mutex_group
bw
2
1 31
97 0
end_mutex_group
begin_mutex_group
bw
2
1 31
99 0
end_mutex_group
begin_mutex_group
bw
2
1 31
101 0
end_mutex_group
begin_mutex_group
bw
2
1 31
103 0
end_mutex_group
begin_mutex_group
bw
2
1 31
105 0
end_mutex_group
begin_mutex_group
bw
2
1 31
107 0
end_mutex_group
begin_mutex_group
bw
2
1 31
109 0
end_mutex_group
begin_mutex_group
bw
2
1 31
111 0
end_mutex_group
begin_mutex_group
bw
2
1 31
113 0
end_mutex_group
begin_mutex_group
bw
2
1 31
115 0
end_mutex_group
begin_mutex_group
bw
2
1 31
117 0
end_mutex_group
begin_mutex_group
bw
2
1 31
119 0
end_mutex_group
begin_mutex_group
bw
2
1 31
121 0
end_mutex_group
begin_mutex_group
bw
2
1 31
123 0
end_mutex_group
begin_mutex_group
bw
2
1 31
125 0
end_mutex_group
begin_mutex_group
bw
2
1 31
127 0
end_mutex_group
begin_mutex_group
bw
2
1 31
129 0
end_mutex_group
begin_mutex_group
bw
2
1 31
131 0
end_mutex_group
begin_mutex_group
bw
2
1 31
133 0
end_mutex_group
begin_mutex_group
bw
2
1 31
135 0
end_mutex_group
begin_mutex_group
bw
2
1 31
137 0
end_mutex_group
begin_mutex_group
bw
2
1 31
139 0
end_mutex_group
begin_mutex_group
bw
2
1 31
141 0
end_mutex_group
begin_mutex_group
bw
2
1 31
143 0
end_mutex_group
begin_mutex_group
bw
2
1 31
145 0
end_mutex_group
begin_mutex_group
bw
2
1 31
147 0
end_mutex_group
begin_mutex_group
bw
2
1 31
149 0
end_mutex_group
begin_mutex_group
bw
2
1 32
3 0
end_mutex_group
begin_mutex_group
bw
2
1 32
5 0
end_mutex_group
begin_mutex_group
bw
2
1 32
7 0
end_mutex_group
begin_mutex_group
bw
2
1 32
9 0
end_mutex_group
begin_mutex_group
bw
2
1 32
11 0
end_mutex_group
begin_mutex_group
bw
2
1 32
13 0
end_mutex_group
begin_mutex_group
bw
2
1 32
15 0
end_mutex_group
begin_mutex_group
bw
2
1 32
17 0
end_mutex_group
begin_mutex_group
bw
2
1 32
19 0
end_mutex_group
begin_mutex_group
bw
2
1 32
21 0
end_mutex_group
begin_mutex_group
bw
2
1 32
23 0
end_mutex_group
begin_mutex_group
bw
2
1 32
25 0
end_mutex_group
begin_mutex_group
bw
2
1 32
27 0
end_mutex_group
begin_mutex_group
bw
2
1 32
29 0
end_mutex_group
begin_mutex_group
bw
2
1 32
31 0
end_mutex_group
begin_mutex_group
bw
2
1 32
33 0
end_mutex_group
begin_mutex_group
bw
2
1 32
35 0
end_mutex_group
begin_mutex_group
bw
2
1 32
37 0
end_mutex_group
begin_mutex_group
bw
2
1 32
39 0
end_mutex_group
begin_mutex_group
bw
2
1 32
41 0
end_mutex_group
begin_mutex_group
bw
2
1 32
43 0
end_mutex_group
begin_mutex_group
bw
2
1 32
45 0
end_mutex_group
begin_mutex_group
bw
2
1 32
47 0
end_mutex_group
begin_mutex_group
bw
2
1 32
49 0
end_mutex_group
begin_mutex_group
bw
2
1 32
51 0
end_mutex_group
begin_mutex_group
bw
2
1 32
53 0
end_mutex_group
begin_mutex_group
bw
2
1 32
55 0
end_mutex_group
begin_mutex_group
bw
2
1 32
57 0
end_mutex_group
begin_mutex_group
bw
2
1 32
59 0
end_mutex_group
begin_mutex_group
bw
2
1 32
61 0
end_mutex_group
begin_mutex_group
bw
2
1 32
63 0
end_mutex_group
begin_mutex_group
bw
2
1 32
65 0
end_mutex_group
begin_mutex_group
bw
2
1 32
67 0
end_mutex_group
begin_mutex_group
bw
2
1 32
69 0
end_mutex_group
begin_mutex_group
bw
2
1 32
71 0
end_mutex_group
begin_mutex_group
bw
2
1 32
73 0
end_mutex_group
begin_mutex_group
bw
2
1 32
75 0
end_mutex_group
begin_mutex_group
bw
2
1 32
77 0
end_mutex_group
begin_mutex_group
bw
2
1 32
79 0
end_mutex_group
begin_mutex_group
bw
2
1 32
81 0
end_mutex_group
begin_mutex_group
bw
2
1 32
83 0
end_mutex_group
begin_mutex_group
bw
2
1 32
85 0
end_mutex_group
begin_mutex_group
bw
2
1 32
87 0
end_mutex_group
begin_mutex_group
bw
2
1 32
89 0
end_mutex_group
begin_mutex_group
bw
2
1 32
91 0
end_mutex_group
begin_mutex_group
bw
2
1 32
93 0
end_mutex_group
begin_mutex_group
bw
2
1 32
95 0
end_mutex_group
begin_mutex_group
bw
2
1 32
97 0
end_mutex_group
begin_mutex_group
bw
2
1 32
99 0
end_mutex_group
begin_mutex_group
bw
2
1 32
101 0
end_mutex_group
begin_mutex_group
bw
2
1 32
103 0
end_mutex_group
begin_mutex_group
bw
2
1 32
105 0
end_mutex_group
begin_mutex_group
bw
2
1 32
107 0
end_mutex_group
begin_mutex_group
bw
2
1 32
109 0
end_mutex_group
begin_mutex_group
bw
2
1 32
111 0
end_mutex_group
begin_mutex_group
bw
2
1 32
113 0
end_mutex_group
begin_mutex_group
bw
2
1 32
115 0
end_mutex_group
begin_mutex_group
bw
2
1 32
117 0
end_mutex_group
begin_mutex_group
bw
2
1 32
119 0
end_mutex_group
begin_mutex_group
bw
2
1 32
121 0
end_mutex_group
begin_mutex_group
bw
2
1 32
123 0
end_mutex_group
begin_mutex_group
bw
2
1 32
125 0
end_mutex_group
begin_mutex_group
bw
2
1 32
127 0
end_mutex_group
begin_mutex_group
bw
2
1 32
129 0
end_mutex_group
begin_mutex_group
bw
2
1 32
131 0
end_mutex_group
begin_mutex_group
bw
2
1 32
133 0
end_mutex_group
begin_mutex_group
bw
2
1 32
135 0
end_mutex_group
begin_mutex_group
bw
2
1 32
137 0
end_mutex_group
begin_mutex_group
bw
2
1 32
139 0
end_mutex_group
begin_mutex_group
bw
2
1 32
141 0
end_mutex_group
begin_mutex_group
bw
2
1 32
143 0
end_mutex_group
begin_mutex_group
bw
2
1 32
145 0
end_mutex_group
begin_mutex_group
bw
2
1 32
147 0
end_mutex_group
begin_mutex_group
bw
2
1 32
149 0
end_mutex_group
begin_mutex_group
bw
2
1 33
3 0
end_mutex_group
begin_mutex_group
bw
2
1 33
5 0
end_mutex_group
begin_mutex_group
bw
2
1 33
7 0
end_mutex_group
begin_mutex_group
bw
2
1 33
9 0
end_mutex_group
begin_mutex_group
bw
2
1 33
11 0
end_mutex_group
begin_mutex_group
bw
2
1 33
13 0
end_mutex_group
begin_mutex_group
bw
2
1 33
15 0
end_mutex_group
begin_mutex_group
bw
2
1 33
17 0
end_mutex_group
begin_mutex_group
bw
2
1 33
19 0
end_mutex_group
begin_mutex_group
bw
2
1 33
21 0
end_mutex_group
begin_mutex_group
bw
2
1 33
23 0
end_mutex_group
begin_mutex_group
bw
2
1 33
25 0
end_mutex_group
begin_mutex_group
bw
2
1 33
27 0
end_mutex_group
begin_mutex_group
bw
2
1 33
29 0
end_mutex_group
begin_mutex_group
bw
2
1 33
31 0
end_mutex_group
begin_mutex_group
bw
2
1 33
33 0
end_mutex_group
begin_mutex_group
bw
2
1 33
35 0
end_mutex_group
begin_mutex_group
bw
2
1 33
37 0
end_mutex_group
begin_mutex_group
bw
2
1 33
39 0
end_mutex_group
begin_mutex_group
bw
2
1 33
41 0
end_mutex_group
begin_mutex_group
bw
2
1 33
43 0
end_mutex_group
begin_mutex_group
bw
2
1 33
45 0
end_mutex_group
begin_mutex_group
bw
2
1 33
47 0
end_mutex_group
begin_mutex_group
bw
2
1 33
49 0
end_mutex_group
begin_mutex_group
bw
2
1 33
51 0
end_mutex_group
begin_mutex_group
bw
2
1 33
53 0
end_mutex_group
begin_mutex_group
bw
2
1 33
55 0
end_mutex_group
begin_mutex_group
bw
2
1 33
57 0
end_mutex_group
begin_mutex_group
bw
2
1 33
59 0
end_mutex_group
begin_mutex_group
bw
2
1 33
61 0
end_mutex_group
begin_mutex_group
bw
2
1 33
63 0
end_mutex_group
begin_mutex_group
bw
2
1 33
65 0
end_mutex_group
begin_mutex_group
bw
2
1 33
67 0
end_mutex_group
begin_mutex_group
bw
2
1 33
69 0
end_mutex_group
begin_mutex_group
bw
2
1 33
71 0
end_mutex_group
begin_mutex_group
bw
2
1 33
73 0
end_mutex_group
begin_mutex_group
bw
2
1 33
75 0
end_mutex_group
begin_mutex_group
bw
2
1 33
77 0
end_mutex_group
begin_mutex_group
bw
2
1 33
79 0
end_mutex_group
begin_mutex_group
bw
2
1 33
81 0
end_mutex_group
begin_mutex_group
bw
2
1 33
83 0
end_mutex_group
begin_mutex_group
bw
2
1 33
85 0
end_mutex_group
begin_mutex_group
bw
2
1 33
87 0
end_mutex_group
begin_mutex_group
bw
2
1 33
89 0
end_mutex_group
begin_mutex_group
bw
2
1 33
91 0
end_mutex_group
begin_mutex_group
bw
2
1 33
93 0
end_mutex_group
begin_mutex_group
bw
2
1 33
95 0
end_mutex_group
begin_mutex_group
bw
2
1 33
97 0
end_mutex_group
begin_mutex_group
bw
2
1 33
99 0
end_mutex_group
begin_mutex_group
bw
2
1 33
101 0
end_mutex_group
begin_mutex_group
bw
2
1 33
103 0
end_mutex_group
begin_mutex_group
bw
2
1 33
105 0
end_mutex_group
begin_mutex_group
bw
2
1 33
107 0
end_mutex_group
begin_mutex_group
bw
2
1 33
109 0
end_mutex_group
begin_mutex_group
bw
2
1 33
111 0
end_mutex_group
begin_mutex_group
bw
2
1 33
113 0
end_mutex_group
begin_mutex_group
bw
2
1 33
115 0
end_mutex_group
begin_mutex_group
bw
2
1 33
117 0
end_mutex_group
begin_mutex_group
bw
2
1 33
119 0
end_mutex_group
begin_mutex_group
bw
2
1 33
121 0
end_mutex_group
begin_mutex_group
bw
2
1 33
123 0
end_mutex_group
begin_mutex_group
bw
2
1 33
125 0
end_mutex_group
begin_mutex_group
bw
2
1 33
127 0
end_mutex_group
begin_mutex_group
bw
2
1 33
129 0
end_mutex_group
begin_mutex_group
bw
2
1 33
131 0
end_mutex_group
begin_mutex_group
bw
2
1 33
133 0
end_mutex_group
begin_mutex_group
bw
2
1 33
135 0
end_mutex_group
begin_mutex_group
bw
2
1 33
137 0
end_mutex_group
begin_mutex_group
bw
2
1 33
139 0
end_mutex_group
begin_mutex_group
bw
2
1 33
141 0
end_mutex_group
begin_mutex_group
bw
2
1 33
143 0
end_mutex_group
begin_mutex_group
bw
2
1 33
145 0
end_mutex_group
begin_mutex_group
bw
2
1 33
147 0
end_mutex_group
begin_mutex_group
bw
2
1 33
149 0
end_mutex_group
begin_mutex_group
bw
2
1 34
3 0
end_mutex_group
begin_mutex_group
bw
2
1 34
5 0
end_mutex_group
begin_mutex_group
bw
2
1 34
7 0
end_mutex_group
begin_mutex_group
bw
2
1 34
9 0
end_mutex_group
begin_mutex_group
bw
2
1 34
11 0
end_mutex_group
begin_mutex_group
bw
2
1 34
13 0
end_mutex_group
begin_mutex_group
bw
2
1 34
15 0
end_mutex_group
begin_mutex_group
bw
2
1 34
17 0
end_mutex_group
begin_mutex_group
bw
2
1 34
19 0
end_mutex_group
begin_mutex_group
bw
2
1 34
21 0
end_mutex_group
begin_mutex_group
bw
2
1 34
23 0
end_mutex_group
begin_mutex_group
bw
2
1 34
25 0
end_mutex_group
begin_mutex_group
bw
2
1 34
27 0
end_mutex_group
begin_mutex_group
bw
2
1 34
29 0
end_mutex_group
begin_mutex_group
bw
2
1 34
31 0
end_mutex_group
begin_mutex_group
bw
2
1 34
33 0
end_mutex_group
begin_mutex_group
bw
2
1 34
35 0
end_mutex_group
begin_mutex_group
bw
2
1 34
37 0
end_mutex_group
begin_mutex_group
bw
2
1 34
39 0
end_mutex_group
begin_mutex_group
bw
2
1 34
41 0
end_mutex_group
begin_mutex_group
bw
2
1 34
43 0
end_mutex_group
begin_mutex_group
bw
2
1 34
45 0
end_mutex_group
begin_mutex_group
bw
2
1 34
47 0
end_mutex_group
begin_mutex_group
bw
2
1 34
49 0
end_mutex_group
begin_mutex_group
bw
2
1 34
51 0
end_mutex_group
begin_mutex_group
bw
2
1 34
53 0
end_mutex_group
begin_mutex_group
bw
2
1 34
55 0
end_mutex_group
begin_mutex_group
bw
2
1 34
57 0
end_mutex_group
begin_mutex_group
bw
2
1 34
59 0
end_mutex_group
begin_mutex_group
bw
2
1 34
61 0
end_mutex_group
begin_mutex_group
bw
2
1 34
63 0
end_mutex_group
begin_mutex_group
bw
2
1 34
65 0
end_mutex_group
begin_mutex_group
bw
2
1 34
67 0
end_mutex_group
begin_mutex_group
bw
2
1 34
69 0
end_mutex_group
begin_mutex_group
bw
2
1 34
71 0
end_mutex_group
begin_mutex_group
bw
2
1 34
73 0
end_mutex_group
begin_mutex_group
bw
2
1 34
75 0
end_mutex_group
begin_mutex_group
bw
2
1 34
77 0
end_mutex_group
begin_mutex_group
bw
2
1 34
79 0
end_mutex_group
begin_mutex_group
bw
2
1 34
81 0
end_mutex_group
begin_mutex_group
bw
2
1 34
83 0
end_mutex_group
begin_mutex_group
bw
2
1 34
85 0
end_mutex_group
begin_mutex_group
bw
2
1 34
87 0
end_mutex_group
begin_mutex_group
bw
2
1 34
89 0
end_mutex_group
begin_mutex_group
bw
2
1 34
91 0
end_mutex_group
begin_mutex_group
bw
2
1 34
93 0
end_mutex_group
begin_mutex_group
bw
2
1 34
95 0
end_mutex_group
begin_mutex_group
bw
2
1 34
97 0
end_mutex_group
begin_mutex_group
bw
2
1 34
99 0
end_mutex_group
begin_mutex_group
bw
2
1 34
101 0
end_mutex_group
begin_mutex_group
bw
2
1 34
103 0
end_mutex_group
begin_mutex_group
bw
2
1 34
105 0
end_mutex_group
begin_mutex_group
bw
2
1 34
107 0
end_mutex_group
begin_mutex_group
bw
2
1 34
109 0
end_mutex_group
begin_mutex_group
bw
2
1 34
111 0
end_mutex_group
begin_mutex_group
bw
2
1 34
113 0
end_mutex_group
begin_mutex_group
bw
2
1 34
115 0
end_mutex_group
begin_mutex_group
bw
2
1 34
117 0
end_mutex_group
begin_mutex_group
bw
2
1 34
119 0
end_mutex_group
begin_mutex_group
bw
2
1 34
121 0
end_mutex_group
begin_mutex_group
bw
2
1 34
123 0
end_mutex_group
begin_mutex_group
bw
2
1 34
125 0
end_mutex_group
begin_mutex_group
bw
2
1 34
127 0
end_mutex_group
begin_mutex_group
bw
2
1 34
129 0
end_mutex_group
begin_mutex_group
bw
2
1 34
131 0
end_mutex_group
begin_mutex_group
bw
2
1 34
133 0
end_mutex_group
begin_mutex_group
bw
2
1 34
135 0
end_mutex_group
begin_mutex_group
bw
2
1 34
137 0
end_mutex_group
begin_mutex_group
bw
2
1 34
139 0
end_mutex_group
begin_mutex_group
bw
2
1 34
141 0
end_mutex_group
begin_mutex_group
bw
2
1 34
143 0
end_mutex_group
begin_mutex_group
bw
2
1 34
145 0
end_mutex_group
begin_mutex_group
bw
2
1 34
147 0
end_mutex_group
begin_mutex_group
bw
2
1 34
149 0
end_mutex_group
begin_mutex_group
bw
2
1 35
3 0
end_mutex_group
begin_mutex_group
bw
2
1 35
5 0
end_mutex_group
begin_mutex_group
bw
2
1 35
7 0
end_mutex_group
begin_mutex_group
bw
2
1 35
9 0
end_mutex_group
begin_mutex_group
bw
2
1 35
11 0
end_mutex_group
begin_mutex_group
bw
2
1 35
13 0
end_mutex_group
begin_mutex_group
bw
2
1 35
15 0
end_mutex_group
begin_mutex_group
bw
2
1 35
17 0
end_mutex_group
begin_mutex_group
bw
2
1 35
19 0
end_mutex_group
begin_mutex_group
bw
2
1 35
21 0
end_mutex_group
begin_mutex_group
bw
2
1 35
23 0
end_mutex_group
begin_mutex_group
bw
2
1 35
25 0
end_mutex_group
begin_mutex_group
bw
2
1 35
27 0
end_mutex_group
begin_mutex_group
bw
2
1 35
29 0
end_mutex_group
begin_mutex_group
bw
2
1 35
31 0
end_mutex_group
begin_mutex_group
bw
2
1 35
33 0
end_mutex_group
begin_mutex_group
bw
2
1 35
35 0
end_mutex_group
begin_mutex_group
bw
2
1 35
37 0
end_mutex_group
begin_mutex_group
bw
2
1 35
39 0
end_mutex_group
begin_mutex_group
bw
2
1 35
41 0
end_mutex_group
begin_mutex_group
bw
2
1 35
43 0
end_mutex_group
begin_mutex_group
bw
2
1 35
45 0
end_mutex_group
begin_mutex_group
bw
2
1 35
47 0
end_mutex_group
begin_mutex_group
bw
2
1 35
49 0
end_mutex_group
begin_mutex_group
bw
2
1 35
51 0
end_mutex_group
begin_mutex_group
bw
2
1 35
53 0
end_mutex_group
begin_mutex_group
bw
2
1 35
55 0
end_mutex_group
begin_mutex_group
bw
2
1 35
57 0
end_mutex_group
begin_mutex_group
bw
2
1 35
59 0
end_mutex_group
begin_mutex_group
bw
2
1 35
61 0
end_mutex_group
begin_mutex_group
bw
2
1 35
63 0
end_mutex_group
begin_mutex_group
bw
2
1 35
65 0
end_mutex_group
begin_mutex_group
bw
2
1 35
67 0
end_mutex_group
begin_mutex_group
bw
2
1 35
69 0
end_mutex_group
begin_mutex_group
bw
2
1 35
71 0
end_mutex_group
begin_mutex_group
bw
2
1 35
73 0
end_mutex_group
begin_mutex_group
bw
2
1 35
75 0
end_mutex_group
begin_mutex_group
bw
2
1 35
77 0
end_mutex_group
begin_mutex_group
bw
2
1 35
79 0
end_mutex_group
begin_mutex_group
bw
2
1 35
81 0
end_mutex_group
begin_mutex_group
bw
2
1 35
83 0
end_mutex_group
begin_mutex_group
bw
2
1 35
85 0
end_mutex_group
begin_mutex_group
bw
2
1 35
87 0
end_mutex_group
begin_mutex_group
bw
2
1 35
89 0
end_mutex_group
begin_mutex_group
bw
2
1 35
91 0
end_mutex_group
begin_mutex_group
bw
2
1 35
93 0
end_mutex_group
begin_mutex_group
bw
2
1 35
95 0
end_mutex_group
begin_mutex_group
bw
2
1 35
97 0
end_mutex_group
begin_mutex_group
bw
2
1 35
99 0
end_mutex_group
begin_mutex_group
bw
2
1 35
101 0
end_mutex_group
begin_mutex_group
bw
2
1 35
103 0
end_mutex_group
begin_mutex_group
bw
2
1 35
105 0
end_mutex_group
begin_mutex_group
bw
2
1 35
107 0
end_mutex_group
begin_mutex_group
bw
2
1 35
109 0
end_mutex_group
begin_mutex_group
bw
2
1 35
111 0
end_mutex_group
begin_mutex_group
bw
2
1 35
113 0
end_mutex_group
begin_mutex_group
bw
2
1 35
115 0
end_mutex_group
begin_mutex_group
bw
2
1 35
117 0
end_mutex_group
begin_mutex_group
bw
2
1 35
119 0
end_mutex_group
begin_mutex_group
bw
2
1 35
121 0
end_mutex_group
begin_mutex_group
bw
2
1 35
123 0
end_mutex_group
begin_mutex_group
bw
2
1 35
125 0
end_mutex_group
begin_mutex_group
bw
2
1 35
127 0
end_mutex_group
begin_mutex_group
bw
2
1 35
129 0
end_mutex_group
begin_mutex_group
bw
2
1 35
131 0
end_mutex_group
begin_mutex_group
bw
2
1 35
133 0
end_mutex_group
begin_mutex_group
bw
2
1 35
135 0
end_mutex_group
begin_mutex_group
bw
2
1 35
137 0
end_mutex_group
begin_mutex_group
bw
2
1 35
139 0
end_mutex_group
begin_mutex_group
bw
2
1 35
141 0
end_mutex_group
begin_mutex_group
bw
2
1 35
143 0
end_mutex_group
begin_mutex_group
bw
2
1 35
145 0
end_mutex_group
begin_mutex_group
bw
2
1 35
147 0
end_mutex_group
begin_mutex_group
bw
2
1 35
149 0
end_mutex_group
begin_mutex_group
bw
2
1 36
3 0
end_mutex_group
begin_mutex_group
bw
2
1 36
5 0
end_mutex_group
begin_mutex_group
bw
2
1 36
7 0
end_mutex_group
begin_mutex_group
bw
2
1 36
9 0
end_mutex_group
begin_mutex_group
bw
2
1 36
11 0
end_mutex_group
begin_mutex_group
bw
2
1 36
13 0
end_mutex_group
begin_mutex_group
bw
2
1 36
15 0
end_mutex_group
begin_mutex_group
bw
2
1 36
17 0
end_mutex_group
begin_mutex_group
bw
2
1 36
19 0
end_mutex_group
begin_mutex_group
bw
2
1 36
21 0
end_mutex_group
begin_mutex_group
bw
2
1 36
23 0
end_mutex_group
begin_mutex_group
bw
2
1 36
25 0
end_mutex_group
begin_mutex_group
bw
2
1 36
27 0
end_mutex_group
begin_mutex_group
bw
2
1 36
29 0
end_mutex_group
begin_mutex_group
bw
2
1 36
31 0
end_mutex_group
begin_mutex_group
bw
2
1 36
33 0
end_mutex_group
begin_mutex_group
bw
2
1 36
35 0
end_mutex_group
begin_mutex_group
bw
2
1 36
37 0
end_mutex_group
begin_mutex_group
bw
2
1 36
39 0
end_mutex_group
begin_mutex_group
bw
2
1 36
41 0
end_mutex_group
begin_mutex_group
bw
2
1 36
43 0
end_mutex_group
begin_mutex_group
bw
2
1 36
45 0
end_mutex_group
begin_mutex_group
bw
2
1 36
47 0
end_mutex_group
begin_mutex_group
bw
2
1 36
49 0
end_mutex_group
begin_mutex_group
bw
2
1 36
51 0
end_mutex_group
begin_mutex_group
bw
2
1 36
53 0
end_mutex_group
begin_mutex_group
bw
2
1 36
55 0
end_mutex_group
begin_mutex_group
bw
2
1 36
57 0
end_mutex_group
begin_mutex_group
bw
2
1 36
59 0
end_mutex_group
begin_mutex_group
bw
2
1 36
61 0
end_mutex_group
begin_mutex_group
bw
2
1 36
63 0
end_mutex_group
begin_mutex_group
bw
2
1 36
65 0
end_mutex_group
begin_mutex_group
bw
2
1 36
67 0
end_mutex_group
begin_mutex_group
bw
2
1 36
69 0
end_mutex_group
begin_mutex_group
bw
2
1 36
71 0
end_mutex_group
begin_mutex_group
bw
2
1 36
73 0
end_mutex_group
begin_mutex_group
bw
2
1 36
75 0
end_mutex_group
begin_mutex_group
bw
2
1 36
77 0
end_mutex_group
begin_mutex_group
bw
2
1 36
79 0
end_mutex_group
begin_mutex_group
bw
2
1 36
81 0
end_mutex_group
begin_mutex_group
bw
2
1 36
83 0
end_mutex_group
begin_mutex_group
bw
2
1 36
85 0
end_mutex_group
begin_mutex_group
bw
2
1 36
87 0
end_mutex_group
begin_mutex_group
bw
2
1 36
89 0
end_mutex_group
begin_mutex_group
bw
2
1 36
91 0
end_mutex_group
begin_mutex_group
bw
2
1 36
93 0
end_mutex_group
begin_mutex_group
bw
2
1 36
95 0
end_mutex_group
begin_mutex_group
bw
2
1 36
97 0
end_mutex_group
begin_mutex_group
bw
2
1 36
99 0
end_mutex_group
begin_mutex_group
bw
2
1 36
101 0
end_mutex_group
begin_mutex_group
bw
2
1 36
103 0
end_mutex_group
begin_mutex_group
bw
2
1 36
105 0
end_mutex_group
begin_mutex_group
bw
2
1 36
107 0
end_mutex_group
begin_mutex_group
bw
2
1 36
109 0
end_mutex_group
begin_mutex_group
bw
2
1 36
111 0
end_mutex_group
begin_mutex_group
bw
2
1 36
113 0
end_mutex_group
begin_mutex_group
bw
2
1 36
115 0
end_mutex_group
begin_mutex_group
bw
2
1 36
117 0
end_mutex_group
begin_mutex_group
bw
2
1 36
119 0
end_mutex_group
begin_mutex_group
bw
2
1 36
121 0
end_mutex_group
begin_mutex_group
bw
2
1 36
123 0
end_mutex_group
begin_mutex_group
bw
2
1 36
125 0
end_mutex_group
begin_mutex_group
bw
2
1 36
127 0
end_mutex_group
begin_mutex_group
bw
2
1 36
129 0
end_mutex_group
begin_mutex_group
bw
2
1 36
131 0
end_mutex_group
begin_mutex_group
bw
2
1 36
133 0
end_mutex_group
begin_mutex_group
bw
2
1 36
135 0
end_mutex_group
begin_mutex_group
bw
2
1 36
137 0
end_mutex_group
begin_mutex_group
bw
2
1 36
139 0
end_mutex_group
begin_mutex_group
bw
2
1 36
141 0
end_mutex_group
begin_mutex_group
bw
2
1 36
143 0
end_mutex_group
begin_mutex_group
bw
2
1 36
145 0
end_mutex_group
begin_mutex_group
bw
2
1 36
147 0
end_mutex_group
begin_mutex_group
bw
2
1 36
149 0
end_mutex_group
begin_mutex_group
bw
2
1 37
3 0
end_mutex_group
begin_mutex_group
bw
2
1 37
5 0
end_mutex_group
begin_mutex_group
bw
2
1 37
7 0
end_mutex_group
begin_mutex_group
bw
2
1 37
9 0
end_mutex_group
begin_mutex_group
bw
2
1 37
11 0
end_mutex_group
begin_mutex_group
bw
2
1 37
13 0
end_mutex_group
begin_mutex_group
bw
2
1 37
15 0
end_mutex_group
begin_mutex_group
bw
2
1 37
17 0
end_mutex_group
begin_mutex_group
bw
2
1 37
19 0
end_mutex_group
begin_mutex_group
bw
2
1 37
21 0
end_mutex_group
begin_mutex_group
bw
2
1 37
23 0
end_mutex_group
begin_mutex_group
bw
2
1 37
25 0
end_mutex_group
begin_mutex_group
bw
2
1 37
27 0
end_mutex_group
begin_mutex_group
bw
2
1 37
29 0
end_mutex_group
begin_mutex_group
bw
2
1 37
31 0
end_mutex_group
begin_mutex_group
bw
2
1 37
33 0
end_mutex_group
begin_mutex_group
bw
2
1 37
35 0
end_mutex_group
begin_mutex_group
bw
2
1 37
37 0
end_mutex_group
begin_mutex_group
bw
2
1 37
39 0
end_mutex_group
begin_mutex_group
bw
2
1 37
41 0
end_mutex_group
begin_mutex_group
bw
2
1 37
43 0
end_mutex_group
begin_mutex_group
bw
2
1 37
45 0
end_mutex_group
begin_mutex_group
bw
2
1 37
47 0
end_mutex_group
begin_mutex_group
bw
2
1 37
49 0
end_mutex_group
begin_mutex_group
bw
2
1 37
51 0
end_mutex_group
begin_mutex_group
bw
2
1 37
53 0
end_mutex_group
begin_mutex_group
bw
2
1 37
55 0
end_mutex_group
begin_mutex_group
bw
2
1 37
57 0
end_mutex_group
begin_mutex_group
bw
2
1 37
59 0
end_mutex_group
begin_mutex_group
bw
2
1 37
61 0
end_mutex_group
begin_mutex_group
bw
2
1 37
63 0
end_mutex_group
begin_mutex_group
bw
2
1 37
65 0
end_mutex_group
begin_mutex_group
bw
2
1 37
67 0
end_mutex_group
begin_mutex_group
bw
2
1 37
69 0
end_mutex_group
begin_mutex_group
bw
2
1 37
71 0
end_mutex_group
begin_mutex_group
bw
2
1 37
73 0
end_mutex_group
begin_mutex_group
bw
2
1 37
75 0
end_mutex_group
begin_mutex_group
bw
2
1 37
77 0
end_mutex_group
begin_mutex_group
bw
2
1 37
79 0
end_mutex_group
begin_mutex_group
bw
2
1 37
81 0
end_mutex_group
begin_mutex_group
bw
2
1 37
83 0
end_mutex_group
begin_mutex_group
bw
2
1 37
85 0
end_mutex_group
begin_mutex_group
bw
2
1 37
87 0
end_mutex_group
begin_mutex_group
bw
2
1 37
89 0
end_mutex_group
begin_mutex_group
bw
2
1 37
91 0
end_mutex_group
begin_mutex_group
bw
2
1 37
93 0
end_mutex_group
begin_mutex_group
bw
2
1 37
95 0
end_mutex_group
begin_mutex_group
bw
2
1 37
97 0
end_mutex_group
begin_mutex_group
bw
2
1 37
99 0
end_mutex_group
begin_mutex_group
bw
2
1 37
101 0
end_mutex_group
begin_mutex_group
bw
2
1 37
103 0
end_mutex_group
begin_mutex_group
bw
2
1 37
105 0
end_mutex_group
begin_mutex_group
bw
2
1 37
107 0
end_mutex_group
begin_mutex_group
bw
2
1 37
109 0
end_mutex_group
begin_mutex_group
bw
2
1 37
111 0
end_mutex_group
begin_mutex_group
bw
2
1 37
113 0
end_mutex_group
begin_mutex_group
bw
2
1 37
115 0
end_mutex_group
begin_mutex_group
bw
2
1 37
117 0
end_mutex_group
begin_mutex_group
bw
2
1 37
119 0
end_mutex_group
begin_mutex_group
bw
2
1 37
121 0
end_mutex_group
begin_mutex_group
bw
2
1 37
123 0
end_mutex_group
begin_mutex_group
bw
2
1 37
125 0
end_mutex_group
begin_mutex_group
bw
2
1 37
127 0
end_mutex_group
begin_mutex_group
bw
2
1 37
129 0
end_mutex_group
begin_mutex_group
bw
2
1 37
131 0
end_mutex_group
begin_mutex_group
bw
2
1 37
133 0
end_mutex_group
begin_mutex_group
bw
2
1 37
135 0
end_mutex_group
begin_mutex_group
bw
2
1 37
137 0
end_mutex_group
begin_mutex_group
bw
2
1 37
139 0
end_mutex_group
begin_mutex_group
bw
2
1 37
141 0
end_mutex_group
begin_mutex_group
bw
2
1 37
143 0
end_mutex_group
begin_mutex_group
bw
2
1 37
145 0
end_mutex_group
begin_mutex_group
bw
2
1 37
147 0
end_mutex_group
begin_mutex_group
bw
2
1 37
149 0
end_mutex_group
begin_mutex_group
bw
2
1 38
3 0
end_mutex_group
begin_mutex_group
bw
2
1 38
5 0
end_mutex_group
begin_mutex_group
bw
2
1 38
7 0
end_mutex_group
begin_mutex_group
bw
2
1 38
9 0
end_mutex_group
begin_mutex_group
bw
2
1 38
11 0
end_mutex_group
begin_mutex_group
bw
2
1 38
13 0
end_mutex_group
begin_mutex_group
bw
2
1 38
15 0
end_mutex_group
begin_mutex_group
bw
2
1 38
17 0
end_mutex_group
begin_mutex_group
bw
2
1 38
19 0
end_mutex_group
begin_mutex_group
bw
2
1 38
21 0
end_mutex_group
begin_mutex_group
bw
2
1 38
23 0
end_mutex_group
begin_mutex_group
bw
2
1 38
25 0
end_mutex_group
begin_mutex_group
bw
2
1 38
27 0
end_mutex_group
begin_mutex_group
bw
2
1 38
29 0
end_mutex_group
begin_mutex_group
bw
2
1 38
31 0
end_mutex_group
begin_mutex_group
bw
2
1 38
33 0
end_mutex_group
begin_mutex_group
bw
2
1 38
35 0
end_mutex_group
begin_mutex_group
bw
2
1 38
37 0
end_mutex_group
begin_mutex_group
bw
2
1 38
39 0
end_mutex_group
begin_mutex_group
bw
2
1 38
41 0
end_mutex_group
begin_mutex_group
bw
2
1 38
43 0
end_mutex_group
begin_mutex_group
bw
2
1 38
45 0
end_mutex_group
begin_mutex_group
bw
2
1 38
47 0
end_mutex_group
begin_mutex_group
bw
2
1 38
49 0
end_mutex_group
begin_mutex_group
bw
2
1 38
51 0
end_mutex_group
begin_mutex_group
bw
2
1 38
53 0
end_mutex_group
begin_mutex_group
bw
2
1 38
55 0
end_mutex_group
begin_mutex_group
bw
2
1 38
57 0
end_mutex_group
begin_mutex_group
bw
2
1 38
59 0
end_mutex_group
begin_mutex_group
bw
2
1 38
61 0
end_mutex_group
begin_mutex_group
bw
2
1 38
63 0
end_mutex_group
begin_mutex_group
bw
2
1 38
65 0
end_mutex_group
begin_mutex_group
bw
2
1 38
67 0
end_mutex_group
begin_mutex_group
bw
2
1 38
69 0
end_mutex_group
begin_mutex_group
bw
2
1 38
71 0
end_mutex_group
begin_mutex_group
bw
2
1 38
73 0
end_mutex_group
begin_mutex_group
bw
2
1 38
75 0
end_mutex_group
begin_mutex_group
bw
2
1 38
77 0
end_mutex_group
begin_mutex_group
bw
2
1 38
79 0
end_mutex_group
begin_mutex_group
bw
2
1 38
81 0
end_mutex_group
begin_mutex_group
bw
2
1 38
83 0
end_mutex_group
begin_mutex_group
bw
2
1 38
85 0
end_mutex_group
begin_mutex_group
bw
2
1 38
87 0
end_mutex_group
begin_mutex_group
bw
2
1 38
89 0
end_mutex_group
begin_mutex_group
bw
2
1 38
91 0
end_mutex_group
begin_mutex_group
bw
2
1 38
93 0
end_mutex_group
begin_mutex_group
bw
2
1 38
95 0
end_mutex_group
begin_mutex_group
bw
2
1 38
97 0
end_mutex_group
begin_mutex_group
bw
2
1 38
99 0
end_mutex_group
begin_mutex_group
bw
2
1 38
101 0
end_mutex_group
begin_mutex_group
bw
2
1 38
103 0
end_mutex_group
begin_mutex_group
bw
2
1 38
105 0
end_mutex_group
begin_mutex_group
bw
2
1 38
107 0
end_mutex_group
begin_mutex_group
bw
2
1 38
109 0
end_mutex_group
begin_mutex_group
bw
2
1 38
111 0
end_mutex_group
begin_mutex_group
bw
2
1 38
113 0
end_mutex_group
begin_mutex_group
bw
2
1 38
115 0
end_mutex_group
begin_mutex_group
bw
2
1 38
117 0
end_mutex_group
begin_mutex_group
bw
2
1 38
119 0
end_mutex_group
begin_mutex_group
bw
2
1 38
121 0
end_mutex_group
begin_mutex_group
bw
2
1 38
123 0
end_mutex_group
begin_mutex_group
bw
2
1 38
125 0
end_mutex_group
begin_mutex_group
bw
2
1 38
127 0
end_mutex_group
begin_mutex_group
bw
2
1 38
129 0
end_mutex_group
begin_mutex_group
bw
2
1 38
131 0
end_mutex_group
begin_mutex_group
bw
2
1 38
133 0
end_mutex_group
begin_mutex_group
bw
2
1 38
135 0
end_mutex_group
begin_mutex_group
bw
2
1 38
137 0
end_mutex_group
begin_mutex_group
bw
2
1 38
139 0
end_mutex_group
begin_mutex_group
bw
2
1 38
141 0
end_mutex_group
begin_mutex_group
bw
2
1 38
143 0
end_mutex_group
begin_mutex_group
bw
2
1 38
145 0
end_mutex_group
begin_mutex_group
bw
2
1 38
147 0
end_mutex_group
begin_mutex_group
bw
2
1 38
149 0
end_mutex_group
begin_mutex_group
bw
2
1 39
3 0
end_mutex_group
begin_mutex_group
bw
2
1 39
5 0
end_mutex_group
begin_mutex_group
bw
2
1 39
7 0
end_mutex_group
begin_mutex_group
bw
2
1 39
9 0
end_mutex_group
begin_mutex_group
bw
2
1 39
11 0
end_mutex_group
begin_mutex_group
bw
2
1 39
13 0
end_mutex_group
begin_mutex_group
bw
2
1 39
15 0
end_mutex_group
begin_mutex_group
bw
2
1 39
17 0
end_mutex_group
begin_mutex_group
bw
2
1 39
19 0
end_mutex_group
begin_mutex_group
bw
2
1 39
21 0
end_mutex_group
begin_mutex_group
bw
2
1 39
23 0
end_mutex_group
begin_mutex_group
bw
2
1 39
25 0
end_mutex_group
begin_mutex_group
bw
2
1 39
27 0
end_mutex_group
begin_mutex_group
bw
2
1 39
29 0
end_mutex_group
begin_mutex_group
bw
2
1 39
31 0
end_mutex_group
begin_mutex_group
bw
2
1 39
33 0
end_mutex_group
begin_mutex_group
bw
2
1 39
35 0
end_mutex_group
begin_mutex_group
bw
2
1 39
37 0
end_mutex_group
begin_mutex_group
bw
2
1 39
39 0
end_mutex_group
begin_mutex_group
bw
2
1 39
41 0
end_mutex_group
begin_mutex_group
bw
2
1 39
43 0
end_mutex_group
begin_mutex_group
bw
2
1 39
45 0
end_mutex_group
begin_mutex_group
bw
2
1 39
47 0
end_mutex_group
begin_mutex_group
bw
2
1 39
49 0
end_mutex_group
begin_mutex_group
bw
2
1 39
51 0
end_mutex_group
begin_mutex_group
bw
2
1 39
53 0
end_mutex_group
begin_mutex_group
bw
2
1 39
55 0
end_mutex_group
begin_mutex_group
bw
2
1 39
57 0
end_mutex_group
begin_mutex_group
bw
2
1 39
59 0
end_mutex_group
begin_mutex_group
bw
2
1 39
61 0
end_mutex_group
begin_mutex_group
bw
2
1 39
63 0
end_mutex_group
begin_mutex_group
bw
2
1 39
65 0
end_mutex_group
begin_mutex_group
bw
2
1 39
67 0
end_mutex_group
begin_mutex_group
bw
2
1 39
69 0
end_mutex_group
begin_mutex_group
bw
2
1 39
71 0
end_mutex_group
begin_mutex_group
bw
2
1 39
73 0
end_mutex_group
begin_mutex_group
bw
2
1 39
75 0
end_mutex_group
begin_mutex_group
bw
2
1 39
77 0
end_mutex_group
begin_mutex_group
bw
2
1 39
79 0
end_mutex_group
begin_mutex_group
bw
2
1 39
81 0
end_mutex_group
begin_mutex_group
bw
2
1 39
83 0
end_mutex_group
begin_mutex_group
bw
2
1 39
85 0
end_mutex_group
begin_mutex_group
bw
2
1 39
87 0
end_mutex_group
begin_mutex_group
bw
2
1 39
89 0
end_mutex_group
begin_mutex_group
bw
2
1 39
91 0
end_mutex_group
begin_mutex_group
bw
2
1 39
93 0
end_mutex_group
begin_mutex_group
bw
2
1 39
95 0
end_mutex_group
begin_mutex_group
bw
2
1 39
97 0
end_mutex_group
begin_mutex_group
bw
2
1 39
99 0
end_mutex_group
begin_mutex_group
bw
2
1 39
101 0
end_mutex_group
begin_mutex_group
bw
2
1 39
103 0
end_mutex_group
begin_mutex_group
bw
2
1 39
105 0
end_mutex_group
begin_mutex_group
bw
2
1 39
107 0
end_mutex_group
begin_mutex_group
bw
2
1 39
109 0
end_mutex_group
begin_mutex_group
bw
2
1 39
111 0
end_mutex_group
begin_mutex_group
bw
2
1 39
113 0
end_mutex_group
begin_mutex_group
bw
2
1 39
115 0
end_mutex_group
begin_mutex_group
bw
2
1 39
117 0
end_mutex_group
begin_mutex_group
bw
2
1 39
119 0
end_mutex_group
begin_mutex_group
bw
2
1 39
121 0
end_mutex_group
begin_mutex_group
bw
2
1 39
123 0
end_mutex_group
begin_mutex_group
bw
2
1 39
125 0
end_mutex_group
begin_mutex_group
bw
2
1 39
127 0
end_mutex_group
begin_mutex_group
bw
2
1 39
129 0
end_mutex_group
begin_mutex_group
bw
2
1 39
131 0
end_mutex_group
begin_mutex_group
bw
2
1 39
133 0
end_mutex_group
begin_mutex_group
bw
2
1 39
135 0
end_mutex_group
begin_mutex_group
bw
2
1 39
137 0
end_mutex_group
begin_mutex_group
bw
2
1 39
139 0
end_mutex_group
begin_mutex_group
bw
2
1 39
141 0
end_mutex_group
begin_mutex_group
bw
2
1 39
143 0
end_mutex_group
begin_mutex_group
bw
2
1 39
145 0
end_mutex_group
begin_mutex_group
bw
2
1 39
147 0
end_mutex_group
begin_mutex_group
bw
2
1 39
149 0
end_mutex_group
begin_mutex_group
bw
2
1 40
3 0
end_mutex_group
begin_mutex_group
bw
2
1 40
5 0
end_mutex_group
begin_mutex_group
bw
2
1 40
7 0
end_mutex_group
begin_mutex_group
bw
2
1 40
9 0
end_mutex_group
begin_mutex_group
bw
2
1 40
11 0
end_mutex_group
begin_mutex_group
bw
2
1 40
13 0
end_mutex_group
begin_mutex_group
bw
2
1 40
15 0
end_mutex_group
begin_mutex_group
bw
2
1 40
17 0
end_mutex_group
begin_mutex_group
bw
2
1 40
19 0
end_mutex_group
begin_mutex_group
bw
2
1 40
21 0
end_mutex_group
begin_mutex_group
bw
2
1 40
23 0
end_mutex_group
begin_mutex_group
bw
2
1 40
25 0
end_mutex_group
begin_mutex_group
bw
2
1 40
27 0
end_mutex_group
begin_mutex_group
bw
2
1 40
29 0
end_mutex_group
begin_mutex_group
bw
2
1 40
31 0
end_mutex_group
begin_mutex_group
bw
2
1 40
33 0
end_mutex_group
begin_mutex_group
bw
2
1 40
35 0
end_mutex_group
begin_mutex_group
bw
2
1 40
37 0
end_mutex_group
begin_mutex_group
bw
2
1 40
39 0
end_mutex_group
begin_mutex_group
bw
2
1 40
41 0
end_mutex_group
begin_mutex_group
bw
2
1 40
43 0
end_mutex_group
begin_mutex_group
bw
2
1 40
45 0
end_mutex_group
begin_mutex_group
bw
2
1 40
47 0
end_mutex_group
begin_mutex_group
bw
2
1 40
49 0
end_mutex_group
begin_mutex_group
bw
2
1 40
51 0
end_mutex_group
begin_mutex_group
bw
2
1 40
53 0
end_mutex_group
begin_mutex_group
bw
2
1 40
55 0
end_mutex_group
begin_mutex_group
bw
2
1 40
57 0
end_mutex_group
begin_mutex_group
bw
2
1 40
59 0
end_mutex_group
begin_mutex_group
bw
2
1 40
61 0
end_mutex_group
begin_mutex_group
bw
2
1 40
63 0
end_mutex_group
begin_mutex_group
bw
2
1 40
65 0
end_mutex_group
begin_mutex_group
bw
2
1 40
67 0
end_mutex_group
begin_mutex_group
bw
2
1 40
69 0
end_mutex_group
begin_mutex_group
bw
2
1 40
71 0
end_mutex_group
begin_mutex_group
bw
2
1 40
73 0
end_mutex_group
begin_mutex_group
bw
2
1 40
75 0
end_mutex_group
begin_mutex_group
bw
2
1 40
77 0
end_mutex_group
begin_mutex_group
bw
2
1 40
79 0
end_mutex_group
begin_mutex_group
bw
2
1 40
81 0
end_mutex_group
begin_mutex_group
bw
2
1 40
83 0
end_mutex_group
begin_mutex_group
bw
2
1 40
85 0
end_mutex_group
begin_mutex_group
bw
2
1 40
87 0
end_mutex_group
begin_mutex_group
bw
2
1 40
89 0
end_mutex_group
begin_mutex_group
bw
2
1 40
91 0
end_mutex_group
begin_mutex_group
bw
2
1 40
93 0
end_mutex_group
begin_mutex_group
bw
2
1 40
95 0
end_mutex_group
begin_mutex_group
bw
2
1 40
97 0
end_mutex_group
begin_mutex_group
bw
2
1 40
99 0
end_mutex_group
begin_mutex_group
bw
2
1 40
101 0
end_mutex_group
begin_mutex_group
bw
2
1 40
103 0
end_mutex_group
begin_mutex_group
bw
2
1 40
105 0
end_mutex_group
begin_mutex_group
bw
2
1 40
107 0
end_mutex_group
begin_mutex_group
bw
2
1 40
109 0
end_mutex_group
begin_mutex_group
bw
2
1 40
111 0
end_mutex_group
begin_mutex_group
bw
2
1 40
113 0
end_mutex_group
begin_mutex_group
bw
2
1 40
115 0
end_mutex_group
begin_mutex_group
bw
2
1 40
117 0
end_mutex_group
begin_mutex_group
bw
2
1 40
119 0
end_mutex_group
begin_mutex_group
bw
2
1 40
121 0
end_mutex_group
begin_mutex_group
bw
2
1 40
123 0
end_mutex_group
begin_mutex_group
bw
2
1 40
125 0
end_mutex_group
begin_mutex_group
bw
2
1 40
127 0
end_mutex_group
begin_mutex_group
bw
2
1 40
129 0
end_mutex_group
begin_mutex_group
bw
2
1 40
131 0
end_mutex_group
begin_mutex_group
bw
2
1 40
133 0
end_mutex_group
begin_mutex_group
bw
2
1 40
135 0
end_mutex_group
begin_mutex_group
bw
2
1 40
137 0
end_mutex_group
begin_mutex_group
bw
2
1 40
139 0
end_mutex_group
begin_mutex_group
bw
2
1 40
141 0
end_mutex_group
begin_mutex_group
bw
2
1 40
143 0
end_mutex_group
begin_mutex_group
bw
2
1 40
145 0
end_mutex_group
begin_mutex_group
bw
2
1 40
147 0
end_mutex_group
begin_mutex_group
bw
2
1 40
149 0
end_mutex_group
begin_mutex_group
bw
2
1 41
3 0
end_mutex_group
begin_mutex_group
bw
2
1 41
5 0
end_mutex_group
begin_mutex_group
bw
2
1 41
7 0
end_mutex_group
begin_mutex_group
bw
2
1 41
9 0
end_mutex_group
begin_mutex_group
bw
2
1 41
11 0
end_mutex_group
begin_mutex_group
bw
2
1 41
13 0
end_mutex_group
begin_mutex_group
bw
2
1 41
15 0
end_mutex_group
begin_mutex_group
bw
2
1 41
17 0
end_mutex_group
begin_mutex_group
bw
2
1 41
19 0
end_mutex_group
begin_mutex_group
bw
2
1 41
21 0
end_mutex_group
begin_mutex_group
bw
2
1 41
23 0
end_mutex_group
begin_mutex_group
bw
2
1 41
25 0
end_mutex_group
begin_mutex_group
bw
2
1 41
27 0
end_mutex_group
begin_mutex_group
bw
2
1 41
29 0
end_mutex_group
begin_mutex_group
bw
2
1 41
31 0
end_mutex_group
begin_mutex_group
bw
2
1 41
33 0
end_mutex_group
begin_mutex_group
bw
2
1 41
35 0
end_mutex_group
begin_mutex_group
bw
2
1 41
37 0
end_mutex_group
begin_mutex_group
bw
2
1 41
39 0
end_mutex_group
begin_mutex_group
bw
2
1 41
41 0
end_mutex_group
begin_mutex_group
bw
2
1 41
43 0
end_mutex_group
begin_mutex_group
bw
2
1 41
45 0
end_mutex_group
begin_mutex_group
bw
2
1 41
47 0
end_mutex_group
begin_mutex_group
bw
2
1 41
49 0
end_mutex_group
begin_mutex_group
bw
2
1 41
51 0
end_mutex_group
begin_mutex_group
bw
2
1 41
53 0
end_mutex_group
begin_mutex_group
bw
2
1 41
55 0
end_mutex_group
begin_mutex_group
bw
2
1 41
57 0
end_mutex_group
begin_mutex_group
bw
2
1 41
59 0
end_mutex_group
begin_mutex_group
bw
2
1 41
61 0
end_mutex_group
begin_mutex_group
bw
2
1 41
63 0
end_mutex_group
begin_mutex_group
bw
2
1 41
65 0
end_mutex_group
begin_mutex_group
bw
2
1 41
67 0
end_mutex_group
begin_mutex_group
bw
2
1 41
69 0
end_mutex_group
begin_mutex_group
bw
2
1 41
71 0
end_mutex_group
begin_mutex_group
bw
2
1 41
73 0
end_mutex_group
begin_mutex_group
bw
2
1 41
75 0
end_mutex_group
begin_mutex_group
bw
2
1 41
77 0
end_mutex_group
begin_mutex_group
bw
2
1 41
79 0
end_mutex_group
begin_mutex_group
bw
2
1 41
81 0
end_mutex_group
begin_mutex_group
bw
2
1 41
83 0
end_mutex_group
begin_mutex_group
bw
2
1 41
85 0
end_mutex_group
begin_mutex_group
bw
2
1 41
87 0
end_mutex_group
begin_mutex_group
bw
2
1 41
89 0
end_mutex_group
begin_mutex_group
bw
2
1 41
91 0
end_mutex_group
begin_mutex_group
bw
2
1 41
93 0
end_mutex_group
begin_mutex_group
bw
2
1 41
95 0
end_mutex_group
begin_mutex_group
bw
2
1 41
97 0
end_mutex_group
begin_mutex_group
bw
2
1 41
99 0
end_mutex_group
begin_mutex_group
bw
2
1 41
101 0
end_mutex_group
begin_mutex_group
bw
2
1 41
103 0
end_mutex_group
begin_mutex_group
bw
2
1 41
105 0
end_mutex_group
begin_mutex_group
bw
2
1 41
107 0
end_mutex_group
begin_mutex_group
bw
2
1 41
109 0
end_mutex_group
begin_mutex_group
bw
2
1 41
111 0
end_mutex_group
begin_mutex_group
bw
2
1 41
113 0
end_mutex_group
begin_mutex_group
bw
2
1 41
115 0
end_mutex_group
begin_mutex_group
bw
2
1 41
117 0
end_mutex_group
begin_mutex_group
bw
2
1 41
119 0
end_mutex_group
begin_mutex_group
bw
2
1 41
121 0
end_mutex_group
begin_mutex_group
bw
2
1 41
123 0
end_mutex_group
begin_mutex_group
bw
2
1 41
125 0
end_mutex_group
begin_mutex_group
bw
2
1 41
127 0
end_mutex_group
begin_mutex_group
bw
2
1 41
129 0
end_mutex_group
begin_mutex_group
bw
2
1 41
131 0
end_mutex_group
begin_mutex_group
bw
2
1 41
133 0
end_mutex_group
begin_mutex_group
bw
2
1 41
135 0
end_mutex_group
begin_mutex_group
bw
2
1 41
137 0
end_mutex_group
begin_mutex_group
bw
2
1 41
139 0
end_mutex_group
begin_mutex_group
bw
2
1 41
141 0
end_mutex_group
begin_mutex_group
bw
2
1 41
143 0
end_mutex_group
begin_mutex_group
bw
2
1 41
145 0
end_mutex_group
begin_mutex_group
bw
2
1 41
147 0
end_mutex_group
begin_mutex_group
bw
2
1 41
149 0
end_mutex_group
begin_mutex_group
bw
2
1 42
3 0
end_mutex_group
begin_mutex_group
bw
2
1 42
5 0
end_mutex_group
begin_mutex_group
bw
2
1 42
7 0
end_mutex_group
begin_mutex_group
bw
2
1 42
9 0
end_mutex_group
begin_mutex_group
bw
2
1 42
11 0
end_mutex_group
begin_mutex_group
bw
2
1 42
13 0
end_mutex_group
begin_mutex_group
bw
2
1 42
15 0
end_mutex_group
begin_mutex_group
bw
2
1 42
17 0
end_mutex_group
begin_mutex_group
bw
2
1 42
19 0
end_mutex_group
begin_mutex_group
bw
2
1 42
21 0
end_mutex_group
begin_mutex_group
bw
2
1 42
23 0
end_mutex_group
begin_mutex_group
bw
2
1 42
25 0
end_mutex_group
begin_mutex_group
bw
2
1 42
27 0
end_mutex_group
begin_mutex_group
bw
2
1 42
29 0
end_mutex_group
begin_mutex_group
bw
2
1 42
31 0
end_mutex_group
begin_mutex_group
bw
2
1 42
33 0
end_mutex_group
begin_mutex_group
bw
2
1 42
35 0
end_mutex_group
begin_mutex_group
bw
2
1 42
37 0
end_mutex_group
begin_mutex_group
bw
2
1 42
39 0
end_mutex_group
begin_mutex_group
bw
2
1 42
41 0
end_mutex_group
begin_mutex_group
bw
2
1 42
43 0
end_mutex_group
begin_mutex_group
bw
2
1 42
45 0
end_mutex_group
begin_mutex_group
bw
2
1 42
47 0
end_mutex_group
begin_mutex_group
bw
2
1 42
49 0
end_mutex_group
begin_mutex_group
bw
2
1 42
51 0
end_mutex_group
begin_mutex_group
bw
2
1 42
53 0
end_mutex_group
begin_mutex_group
bw
2
1 42
55 0
end_mutex_group
begin_mutex_group
bw
2
1 42
57 0
end_mutex_group
begin_mutex_group
bw
2
1 42
59 0
end_mutex_group
begin_mutex_group
bw
2
1 42
61 0
end_mutex_group
begin_mutex_group
bw
2
1 42
63 0
end_mutex_group
begin_mutex_group
bw
2
1 42
65 0
end_mutex_group
begin_mutex_group
bw
2
1 42
67 0
end_mutex_group
begin_mutex_group
bw
2
1 42
69 0
end_mutex_group
begin_mutex_group
bw
2
1 42
71 0
end_mutex_group
begin_mutex_group
bw
2
1 42
73 0
end_mutex_group
begin_mutex_group
bw
2
1 42
75 0
end_mutex_group
begin_mutex_group
bw
2
1 42
77 0
end_mutex_group
begin_mutex_group
bw
2
1 42
79 0
end_mutex_group
begin_mutex_group
bw
2
1 42
81 0
end_mutex_group
begin_mutex_group
bw
2
1 42
83 0
end_mutex_group
begin_mutex_group
bw
2
1 42
85 0
end_mutex_group
begin_mutex_group
bw
2
1 42
87 0
end_mutex_group
begin_mutex_group
bw
2
1 42
89 0
end_mutex_group
begin_mutex_group
bw
2
1 42
91 0
end_mutex_group
begin_mutex_group
bw
2
1 42
93 0
end_mutex_group
begin_mutex_group
bw
2
1 42
95 0
end_mutex_group
begin_mutex_group
bw
2
1 42
97 0
end_mutex_group
begin_mutex_group
bw
2
1 42
99 0
end_mutex_group
begin_mutex_group
bw
2
1 42
101 0
end_mutex_group
begin_mutex_group
bw
2
1 42
103 0
end_mutex_group
begin_mutex_group
bw
2
1 42
105 0
end_mutex_group
begin_mutex_group
bw
2
1 42
107 0
end_mutex_group
begin_mutex_group
bw
2
1 42
109 0
end_mutex_group
begin_mutex_group
bw
2
1 42
111 0
end_mutex_group
begin_mutex_group
bw
2
1 42
113 0
end_mutex_group
begin_mutex_group
bw
2
1 42
115 0
end_mutex_group
begin_mutex_group
bw
2
1 42
117 0
end_mutex_group
begin_mutex_group
bw
2
1 42
119 0
end_mutex_group
begin_mutex_group
bw
2
1 42
121 0
end_mutex_group
begin_mutex_group
bw
2
1 42
123 0
end_mutex_group
begin_mutex_group
bw
2
1 42
125 0
end_mutex_group
begin_mutex_group
bw
2
1 42
127 0
end_mutex_group
begin_mutex_group
bw
2
1 42
129 0
end_mutex_group
begin_mutex_group
bw
2
1 42
131 0
end_mutex_group
begin_mutex_group
bw
2
1 42
133 0
end_mutex_group
begin_mutex_group
bw
2
1 42
135 0
end_mutex_group
begin_mutex_group
bw
2
1 42
137 0
end_mutex_group
begin_mutex_group
bw
2
1 42
139 0
end_mutex_group
begin_mutex_group
bw
2
1 42
141 0
end_mutex_group
begin_mutex_group
bw
2
1 42
143 0
end_mutex_group
begin_mutex_group
bw
2
1 42
145 0
end_mutex_group
begin_mutex_group
bw
2
1 42
147 0
end_mutex_group
begin_mutex_group
bw
2
1 42
149 0
end_mutex_group
begin_mutex_group
bw
2
1 43
3 0
end_mutex_group
begin_mutex_group
bw
2
1 43
5 0
end_mutex_group
begin_mutex_group
bw
2
1 43
7 0
end_mutex_group
begin_mutex_group
bw
2
1 43
9 0
end_mutex_group
begin_mutex_group
bw
2
1 43
11 0
end_mutex_group
begin_mutex_group
bw
2
1 43
13 0
end_mutex_group
begin_mutex_group
bw
2
1 43
15 0
end_mutex_group
begin_mutex_group
bw
2
1 43
17 0
end_mutex_group
begin_mutex_group
bw
2
1 43
19 0
end_mutex_group
begin_mutex_group
bw
2
1 43
21 0
end_mutex_group
begin_mutex_group
bw
2
1 43
23 0
end_mutex_group
begin_mutex_group
bw
2
1 43
25 0
end_mutex_group
begin_mutex_group
bw
2
1 43
27 0
end_mutex_group
begin_mutex_group
bw
2
1 43
29 0
end_mutex_group
begin_mutex_group
bw
2
1 43
31 0
end_mutex_group
begin_mutex_group
bw
2
1 43
33 0
end_mutex_group
begin_mutex_group
bw
2
1 43
35 0
end_mutex_group
begin_mutex_group
bw
2
1 43
37 0
end_mutex_group
begin_mutex_group
bw
2
1 43
39 0
end_mutex_group
begin_mutex_group
bw
2
1 43
41 0
end_mutex_group
begin_mutex_group
bw
2
1 43
43 0
end_mutex_group
begin_mutex_group
bw
2
1 43
45 0
end_mutex_group
begin_mutex_group
bw
2
1 43
47 0
end_mutex_group
begin_mutex_group
bw
2
1 43
49 0
end_mutex_group
begin_mutex_group
bw
2
1 43
51 0
end_mutex_group
begin_mutex_group
bw
2
1 43
53 0
end_mutex_group
begin_mutex_group
bw
2
1 43
55 0
end_mutex_group
begin_mutex_group
bw
2
1 43
57 0
end_mutex_group
begin_mutex_group
bw
2
1 43
59 0
end_mutex_group
begin_mutex_group
bw
2
1 43
61 0
end_mutex_group
begin_mutex_group
bw
2
1 43
63 0
end_mutex_group
begin_mutex_group
bw
2
1 43
65 0
end_mutex_group
begin_mutex_group
bw
2
1 43
67 0
end_mutex_group
begin_mutex_group
bw
2
1 43
69 0
end_mutex_group
begin_mutex_group
bw
2
1 43
71 0
end_mutex_group
begin_mutex_group
bw
2
1 43
73 0
end_mutex_group
begin_mutex_group
bw
2
1 43
75 0
end_mutex_group
begin_mutex_group
bw
2
1 43
77 0
end_mutex_group
begin_mutex_group
bw
2
1 43
79 0
end_mutex_group
begin_mutex_group
bw
2
1 43
81 0
end_mutex_group
begin_mutex_group
bw
2
1 43
83 0
end_mutex_group
begin_mutex_group
bw
2
1 43
85 0
end_mutex_group
begin_mutex_group
bw
2
1 43
87 0
end_mutex_group
begin_mutex_group
bw
2
1 43
89 0
end_mutex_group
begin_mutex_group
bw
2
1 43
91 0
end_mutex_group
begin_mutex_group
bw
2
1 43
93 0
end_mutex_group
begin_mutex_group
bw
2
1 43
95 0
end_mutex_group
begin_mutex_group
bw
2
1 43
97 0
end_mutex_group
begin_mutex_group
bw
2
1 43
99 0
end_mutex_group
begin_mutex_group
bw
2
1 43
101 0
end_mutex_group
begin_mutex_group
bw
2
1 43
103 0
end_mutex_group
begin_mutex_group
bw
2
1 43
105 0
end_mutex_group
begin_mutex_group
bw
2
1 43
107 0
end_mutex_group
begin_mutex_group
bw
2
1 43
109 0
end_mutex_group
begin_mutex_group
bw
2
1 43
111 0
end_mutex_group
begin_mutex_group
bw
2
1 43
113 0
end_mutex_group
begin_mutex_group
bw
2
1 43
115 0
end_mutex_group
begin_mutex_group
bw
2
1 43
117 0
end_mutex_group
begin_mutex_group
bw
2
1 43
119 0
end_mutex_group
begin_mutex_group
bw
2
1 43
121 0
end_mutex_group
begin_mutex_group
bw
2
1 43
123 0
end_mutex_group
begin_mutex_group
bw
2
1 43
125 0
end_mutex_group
begin_mutex_group
bw
2
1 43
127 0
end_mutex_group
begin_mutex_group
bw
2
1 43
129 0
end_mutex_group
begin_mutex_group
bw
2
1 43
131 0
end_mutex_group
begin_mutex_group
bw
2
1 43
133 0
end_mutex_group
begin_mutex_group
bw
2
1 43
135 0
end_mutex_group
begin_mutex_group
bw
2
1 43
137 0
end_mutex_group
begin_mutex_group
bw
2
1 43
139 0
end_mutex_group
begin_mutex_group
bw
2
1 43
141 0
end_mutex_group
begin_mutex_group
bw
2
1 43
143 0
end_mutex_group
begin_mutex_group
bw
2
1 43
145 0
end_mutex_group
begin_mutex_group
bw
2
1 43
147 0
end_mutex_group
begin_mutex_group
bw
2
1 43
149 0
end_mutex_group
begin_mutex_group
bw
2
1 44
3 0
end_mutex_group
begin_mutex_group
bw
2
1 44
5 0
end_mutex_group
begin_mutex_group
bw
2
1 44
7 0
end_mutex_group
begin_mutex_group
bw
2
1 44
9 0
end_mutex_group
begin_mutex_group
bw
2
1 44
11 0
end_mutex_group
begin_mutex_group
bw
2
1 44
13 0
end_mutex_group
begin_mutex_group
bw
2
1 44
15 0
end_mutex_group
begin_mutex_group
bw
2
1 44
17 0
end_mutex_group
begin_mutex_group
bw
2
1 44
19 0
end_mutex_group
begin_mutex_group
bw
2
1 44
21 0
end_mutex_group
begin_mutex_group
bw
2
1 44
23 0
end_mutex_group
begin_mutex_group
bw
2
1 44
25 0
end_mutex_group
begin_mutex_group
bw
2
1 44
27 0
end_mutex_group
begin_mutex_group
bw
2
1 44
29 0
end_mutex_group
begin_mutex_group
bw
2
1 44
31 0
end_mutex_group
begin_mutex_group
bw
2
1 44
33 0
end_mutex_group
begin_mutex_group
bw
2
1 44
35 0
end_mutex_group
begin_mutex_group
bw
2
1 44
37 0
end_mutex_group
begin_mutex_group
bw
2
1 44
39 0
end_mutex_group
begin_mutex_group
bw
2
1 44
41 0
end_mutex_group
begin_mutex_group
bw
2
1 44
43 0
end_mutex_group
begin_mutex_group
bw
2
1 44
45 0
end_mutex_group
begin_mutex_group
bw
2
1 44
47 0
end_mutex_group
begin_mutex_group
bw
2
1 44
49 0
end_mutex_group
begin_mutex_group
bw
2
1 44
51 0
end_mutex_group
begin_mutex_group
bw
2
1 44
53 0
end_mutex_group
begin_mutex_group
bw
2
1 44
55 0
end_mutex_group
begin_mutex_group
bw
2
1 44
57 0
end_mutex_group
begin_mutex_group
bw
2
1 44
59 0
end_mutex_group
begin_mutex_group
bw
2
1 44
61 0
end_mutex_group
begin_mutex_group
bw
2
1 44
63 0
end_mutex_group
begin_mutex_group
bw
2
1 44
65 0
end_mutex_group
begin_mutex_group
bw
2
1 44
67 0
end_mutex_group
begin_mutex_group
bw
2
1 44
69 0
end_mutex_group
begin_mutex_group
bw
2
1 44
71 0
end_mutex_group
begin_mutex_group
bw
2
1 44
73 0
end_mutex_group
begin_mutex_group
bw
2
1 44
75 0
end_mutex_group
begin_mutex_group
bw
2
1 44
77 0
end_mutex_group
begin_mutex_group
bw
2
1 44
79 0
end_mutex_group
begin_mutex_group
bw
2
1 44
81 0
end_mutex_group
begin_mutex_group
bw
2
1 44
83 0
end_mutex_group
begin_mutex_group
bw
2
1 44
85 0
end_mutex_group
begin_mutex_group
bw
2
1 44
87 0
end_mutex_group
begin_mutex_group
bw
2
1 44
89 0
end_mutex_group
begin_mutex_group
bw
2
1 44
91 0
end_mutex_group
begin_mutex_group
bw
2
1 44
93 0
end_mutex_group
begin_mutex_group
bw
2
1 44
95 0
end_mutex_group
begin_mutex_group
bw
2
1 44
97 0
end_mutex_group
begin_mutex_group
bw
2
1 44
99 0
end_mutex_group
begin_mutex_group
bw
2
1 44
101 0
end_mutex_group
begin_mutex_group
bw
2
1 44
103 0
end_mutex_group
begin_mutex_group
bw
2
1 44
105 0
end_mutex_group
begin_mutex_group
bw
2
1 44
107 0
end_mutex_group
begin_mutex_group
bw
2
1 44
109 0
end_mutex_group
begin_mutex_group
bw
2
1 44
111 0
end_mutex_group
begin_mutex_group
bw
2
1 44
113 0
end_mutex_group
begin_mutex_group
bw
2
1 44
115 0
end_mutex_group
begin_mutex_group
bw
2
1 44
117 0
end_mutex_group
begin_mutex_group
bw
2
1 44
119 0
end_mutex_group
begin_mutex_group
bw
2
1 44
121 0
end_mutex_group
begin_mutex_group
bw
2
1 44
123 0
end_mutex_group
begin_mutex_group
bw
2
1 44
125 0
end_mutex_group
begin_mutex_group
bw
2
1 44
127 0
end_mutex_group
begin_mutex_group
bw
2
1 44
129 0
end_mutex_group
begin_mutex_group
bw
2
1 44
131 0
end_mutex_group
begin_mutex_group
bw
2
1 44
133 0
end_mutex_group
begin_mutex_group
bw
2
1 44
135 0
end_mutex_group
begin_mutex_group
bw
2
1 44
137 0
end_mutex_group
begin_mutex_group
bw
2
1 44
139 0
end_mutex_group
begin_mutex_group
bw
2
1 44
141 0
end_mutex_group
begin_mutex_group
bw
2
1 44
143 0
end_mutex_group
begin_mutex_group
bw
2
1 44
145 0
end_mutex_group
begin_mutex_group
bw
2
1 44
147 0
end_mutex_group
begin_mutex_group
bw
2
1 44
149 0
end_mutex_group
begin_mutex_group
bw
2
1 45
3 0
end_mutex_group
begin_mutex_group
bw
2
1 45
5 0
end_mutex_group
begin_mutex_group
bw
2
1 45
7 0
end_mutex_group
begin_mutex_group
bw
2
1 45
9 0
end_mutex_group
begin_mutex_group
bw
2
1 45
11 0
end_mutex_group
begin_mutex_group
bw
2
1 45
13 0
end_mutex_group
begin_mutex_group
bw
2
1 45
15 0
end_mutex_group
begin_mutex_group
bw
2
1 45
17 0
end_mutex_group
begin_mutex_group
bw
2
1 45
19 0
end_mutex_group
begin_mutex_group
bw
2
1 45
21 0
end_mutex_group
begin_mutex_group
bw
2
1 45
23 0
end_mutex_group
begin_mutex_group
bw
2
1 45
25 0
end_mutex_group
begin_mutex_group
bw
2
1 45
27 0
end_mutex_group
begin_mutex_group
bw
2
1 45
29 0
end_mutex_group
begin_mutex_group
bw
2
1 45
31 0
end_mutex_group
begin_mutex_group
bw
2
1 45
33 0
end_mutex_group
begin_mutex_group
bw
2
1 45
35 0
end_mutex_group
begin_mutex_group
bw
2
1 45
37 0
end_mutex_group
begin_mutex_group
bw
2
1 45
39 0
end_mutex_group
begin_mutex_group
bw
2
1 45
41 0
end_mutex_group
begin_mutex_group
bw
2
1 45
43 0
end_mutex_group
begin_mutex_group
bw
2
1 45
45 0
end_mutex_group
begin_mutex_group
bw
2
1 45
47 0
end_mutex_group
begin_mutex_group
bw
2
1 45
49 0
end_mutex_group
begin_mutex_group
bw
2
1 45
51 0
end_mutex_group
begin_mutex_group
bw
2
1 45
53 0
end_mutex_group
begin_mutex_group
bw
2
1 45
55 0
end_mutex_group
begin_mutex_group
bw
2
1 45
57 0
end_mutex_group
begin_mutex_group
bw
2
1 45
59 0
end_mutex_group
begin_mutex_group
bw
2
1 45
61 0
end_mutex_group
begin_mutex_group
bw
2
1 45
63 0
end_mutex_group
begin_mutex_group
bw
2
1 45
65 0
end_mutex_group
begin_mutex_group
bw
2
1 45
67 0
end_mutex_group
begin_mutex_group
bw
2
1 45
69 0
end_mutex_group
begin_mutex_group
bw
2
1 45
71 0
end_mutex_group
begin_mutex_group
bw
2
1 45
73 0
end_mutex_group
begin_mutex_group
bw
2
1 45
75 0
end_mutex_group
begin_mutex_group
bw
2
1 45
77 0
end_mutex_group
begin_mutex_group
bw
2
1 45
79 0
end_mutex_group
begin_mutex_group
bw
2
1 45
81 0
end_mutex_group
begin_mutex_group
bw
2
1 45
83 0
end_mutex_group
begin_mutex_group
bw
2
1 45
85 0
end_mutex_group
begin_mutex_group
bw
2
1 45
87 0
end_mutex_group
begin_mutex_group
bw
2
1 45
89 0
end_mutex_group
begin_mutex_group
bw
2
1 45
91 0
end_mutex_group
begin_mutex_group
bw
2
1 45
93 0
end_mutex_group
begin_mutex_group
bw
2
1 45
95 0
end_mutex_group
begin_mutex_group
bw
2
1 45
97 0
end_mutex_group
begin_mutex_group
bw
2
1 45
99 0
end_mutex_group
begin_mutex_group
bw
2
1 45
101 0
end_mutex_group
begin_mutex_group
bw
2
1 45
103 0
end_mutex_group
begin_mutex_group
bw
2
1 45
105 0
end_mutex_group
begin_mutex_group
bw
2
1 45
107 0
end_mutex_group
begin_mutex_group
bw
2
1 45
109 0
end_mutex_group
begin_mutex_group
bw
2
1 45
111 0
end_mutex_group
begin_mutex_group
bw
2
1 45
113 0
end_mutex_group
begin_mutex_group
bw
2
1 45
115 0
end_mutex_group
begin_mutex_group
bw
2
1 45
117 0
end_mutex_group
begin_mutex_group
bw
2
1 45
119 0
end_mutex_group
begin_mutex_group
bw
2
1 45
121 0
end_mutex_group
begin_mutex_group
bw
2
1 45
123 0
end_mutex_group
begin_mutex_group
bw
2
1 45
125 0
end_mutex_group
begin_mutex_group
bw
2
1 45
127 0
end_mutex_group
begin_mutex_group
bw
2
1 45
129 0
end_mutex_group
begin_mutex_group
bw
2
1 45
131 0
end_mutex_group
begin_mutex_group
bw
2
1 45
133 0
end_mutex_group
begin_mutex_group
bw
2
1 45
135 0
end_mutex_group
begin_mutex_group
bw
2
1 45
137 0
end_mutex_group
begin_mutex_group
bw
2
1 45
139 0
end_mutex_group
begin_mutex_group
bw
2
1 45
141 0
end_mutex_group
begin_mutex_group
bw
2
1 45
143 0
end_mutex_group
begin_mutex_group
bw
2
1 45
145 0
end_mutex_group
begin_mutex_group
bw
2
1 45
147 0
end_mutex_group
begin_mutex_group
bw
2
1 45
149 0
end_mutex_group
begin_mutex_group
bw
2
1 46
3 0
end_mutex_group
begin_mutex_group
bw
2
1 46
5 0
end_mutex_group
begin_mutex_group
bw
2
1 46
7 0
end_mutex_group
begin_mutex_group
bw
2
1 46
9 0
end_mutex_group
begin_mutex_group
bw
2
1 46
11 0
end_mutex_group
begin_mutex_group
bw
2
1 46
13 0
end_mutex_group
begin_mutex_group
bw
2
1 46
15 0
end_mutex_group
begin_mutex_group
bw
2
1 46
17 0
end_mutex_group
begin_mutex_group
bw
2
1 46
19 0
end_mutex_group
begin_mutex_group
bw
2
1 46
21 0
end_mutex_group
begin_mutex_group
bw
2
1 46
23 0
end_mutex_group
begin_mutex_group
bw
2
1 46
25 0
end_mutex_group
begin_mutex_group
bw
2
1 46
27 0
end_mutex_group
begin_mutex_group
bw
2
1 46
29 0
end_mutex_group
begin_mutex_group
bw
2
1 46
31 0
end_mutex_group
begin_mutex_group
bw
2
1 46
33 0
end_mutex_group
begin_mutex_group
bw
2
1 46
35 0
end_mutex_group
begin_mutex_group
bw
2
1 46
37 0
end_mutex_group
begin_mutex_group
bw
2
1 46
39 0
end_mutex_group
begin_mutex_group
bw
2
1 46
41 0
end_mutex_group
begin_mutex_group
bw
2
1 46
43 0
end_mutex_group
begin_mutex_group
bw
2
1 46
45 0
end_mutex_group
begin_mutex_group
bw
2
1 46
47 0
end_mutex_group
begin_mutex_group
bw
2
1 46
49 0
end_mutex_group
begin_mutex_group
bw
2
1 46
51 0
end_mutex_group
begin_mutex_group
bw
2
1 46
53 0
end_mutex_group
begin_mutex_group
bw
2
1 46
55 0
end_mutex_group
begin_mutex_group
bw
2
1 46
57 0
end_mutex_group
begin_mutex_group
bw
2
1 46
59 0
end_mutex_group
begin_mutex_group
bw
2
1 46
61 0
end_mutex_group
begin_mutex_group
bw
2
1 46
63 0
end_mutex_group
begin_mutex_group
bw
2
1 46
65 0
end_mutex_group
begin_mutex_group
bw
2
1 46
67 0
end_mutex_group
begin_mutex_group
bw
2
1 46
69 0
end_mutex_group
begin_mutex_group
bw
2
1 46
71 0
end_mutex_group
begin_mutex_group
bw
2
1 46
73 0
end_mutex_group
begin_mutex_group
bw
2
1 46
75 0
end_mutex_group
begin_mutex_group
bw
2
1 46
77 0
end_mutex_group
begin_mutex_group
bw
2
1 46
79 0
end_mutex_group
begin_mutex_group
bw
2
1 46
81 0
end_mutex_group
begin_mutex_group
bw
2
1 46
83 0
end_mutex_group
begin_mutex_group
bw
2
1 46
85 0
end_mutex_group
begin_mutex_group
bw
2
1 46
87 0
end_mutex_group
begin_mutex_group
bw
2
1 46
89 0
end_mutex_group
begin_mutex_group
bw
2
1 46
91 0
end_mutex_group
begin_mutex_group
bw
2
1 46
93 0
end_mutex_group
begin_mutex_group
bw
2
1 46
95 0
end_mutex_group
begin_mutex_group
bw
2
1 46
97 0
end_mutex_group
begin_mutex_group
bw
2
1 46
99 0
end_mutex_group
begin_mutex_group
bw
2
1 46
101 0
end_mutex_group
begin_mutex_group
bw
2
1 46
103 0
end_mutex_group
begin_mutex_group
bw
2
1 46
105 0
end_mutex_group
begin_mutex_group
bw
2
1 46
107 0
end_mutex_group
begin_mutex_group
bw
2
1 46
109 0
end_mutex_group
begin_mutex_group
bw
2
1 46
111 0
end_mutex_group
begin_mutex_group
bw
2
1 46
113 0
end_mutex_group
begin_mutex_group
bw
2
1 46
115 0
end_mutex_group
begin_mutex_group
bw
2
1 46
117 0
end_mutex_group
begin_mutex_group
bw
2
1 46
119 0
end_mutex_group
begin_mutex_group
bw
2
1 46
121 0
end_mutex_group
begin_mutex_group
bw
2
1 46
123 0
end_mutex_group
begin_mutex_group
bw
2
1 46
125 0
end_mutex_group
begin_mutex_group
bw
2
1 46
127 0
end_mutex_group
begin_mutex_group
bw
2
1 46
129 0
end_mutex_group
begin_mutex_group
bw
2
1 46
131 0
end_mutex_group
begin_mutex_group
bw
2
1 46
133 0
end_mutex_group
begin_mutex_group
bw
2
1 46
135 0
end_mutex_group
begin_mutex_group
bw
2
1 46
137 0
end_mutex_group
begin_mutex_group
bw
2
1 46
139 0
end_mutex_group
begin_mutex_group
bw
2
1 46
141 0
end_mutex_group
begin_mutex_group
bw
2
1 46
143 0
end_mutex_group
begin_mutex_group
bw
2
1 46
145 0
end_mutex_group
begin_mutex_group
bw
2
1 46
147 0
end_mutex_group
begin_mutex_group
bw
2
1 46
149 0
end_mutex_group
begin_mutex_group
bw
2
1 47
3 0
end_mutex_group
begin_mutex_group
bw
2
1 47
5 0
end_mutex_group
begin_mutex_group
bw
2
1 47
7 0
end_mutex_group
begin_mutex_group
bw
2
1 47
9 0
end_mutex_group
begin_mutex_group
bw
2
1 47
11 0
end_mutex_group
begin_mutex_group
bw
2
1 47
13 0
end_mutex_group
begin_mutex_group
bw
2
1 47
15 0
end_mutex_group
begin_mutex_group
bw
2
1 47
17 0
end_mutex_group
begin_mutex_group
bw
2
1 47
19 0
end_mutex_group
begin_mutex_group
bw
2
1 47
21 0
end_mutex_group
begin_mutex_group
bw
2
1 47
23 0
end_mutex_group
begin_mutex_group
bw
2
1 47
25 0
end_mutex_group
begin_mutex_group
bw
2
1 47
27 0
end_mutex_group
begin_mutex_group
bw
2
1 47
29 0
end_mutex_group
begin_mutex_group
bw
2
1 47
31 0
end_mutex_group
begin_mutex_group
bw
2
1 47
33 0
end_mutex_group
begin_mutex_group
bw
2
1 47
35 0
end_mutex_group
begin_mutex_group
bw
2
1 47
37 0
end_mutex_group
begin_mutex_group
bw
2
1 47
39 0
end_mutex_group
begin_mutex_group
bw
2
1 47
41 0
end_mutex_group
begin_mutex_group
bw
2
1 47
43 0
end_mutex_group
begin_mutex_group
bw
2
1 47
45 0
end_mutex_group
begin_mutex_group
bw
2
1 47
47 0
end_mutex_group
begin_mutex_group
bw
2
1 47
49 0
end_mutex_group
begin_mutex_group
bw
2
1 47
51 0
end_mutex_group
begin_mutex_group
bw
2
1 47
53 0
end_mutex_group
begin_mutex_group
bw
2
1 47
55 0
end_mutex_group
begin_mutex_group
bw
2
1 47
57 0
end_mutex_group
begin_mutex_group
bw
2
1 47
59 0
end_mutex_group
begin_mutex_group
bw
2
1 47
61 0
end_mutex_group
begin_mutex_group
bw
2
1 47
63 0
end_mutex_group
begin_mutex_group
bw
2
1 47
65 0
end_mutex_group
begin_mutex_group
bw
2
1 47
67 0
end_mutex_group
begin_mutex_group
bw
2
1 47
69 0
end_mutex_group
begin_mutex_group
bw
2
1 47
71 0
end_mutex_group
begin_mutex_group
bw
2
1 47
73 0
end_mutex_group
begin_mutex_group
bw
2
1 47
75 0
end_mutex_group
begin_mutex_group
bw
2
1 47
77 0
end_mutex_group
begin_mutex_group
bw
2
1 47
79 0
end_mutex_group
begin_mutex_group
bw
2
1 47
81 0
end_mutex_group
begin_mutex_group
bw
2
1 47
83 0
end_mutex_group
begin_mutex_group
bw
2
1 47
85 0
end_mutex_group
begin_mutex_group
bw
2
1 47
87 0
end_mutex_group
begin_mutex_group
bw
2
1 47
89 0
end_mutex_group
begin_mutex_group
bw
2
1 47
91 0
end_mutex_group
begin_mutex_group
bw
2
1 47
93 0
end_mutex_group
begin_mutex_group
bw
2
1 47
95 0
end_mutex_group
begin_mutex_group
bw
2
1 47
97 0
end_mutex_group
begin_mutex_group
bw
2
1 47
99 0
end_mutex_group
begin_mutex_group
bw
2
1 47
101 0
end_mutex_group
begin_mutex_group
bw
2
1 47
103 0
end_mutex_group
begin_mutex_group
bw
2
1 47
105 0
end_mutex_group
begin_mutex_group
bw
2
1 47
107 0
end_mutex_group
begin_mutex_group
bw
2
1 47
109 0
end_mutex_group
begin_mutex_group
bw
2
1 47
111 0
end_mutex_group
begin_mutex_group
bw
2
1 47
113 0
end_mutex_group
begin_mutex_group
bw
2
1 47
115 0
end_mutex_group
begin_mutex_group
bw
2
1 47
117 0
end_mutex_group
begin_mutex_group
bw
2
1 47
119 0
end_mutex_group
begin_mutex_group
bw
2
1 47
121 0
end_mutex_group
begin_mutex_group
bw
2
1 47
123 0
end_mutex_group
begin_mutex_group
bw
2
1 47
125 0
end_mutex_group
begin_mutex_group
bw
2
1 47
127 0
end_mutex_group
begin_mutex_group
bw
2
1 47
129 0
end_mutex_group
begin_mutex_group
bw
2
1 47
131 0
end_mutex_group
begin_mutex_group
bw
2
1 47
133 0
end_mutex_group
begin_mutex_group
bw
2
1 47
135 0
end_mutex_group
begin_mutex_group
bw
2
1 47
137 0
end_mutex_group
begin_mutex_group
bw
2
1 47
139 0
end_mutex_group
begin_mutex_group
bw
2
1 47
141 0
end_mutex_group
begin_mutex_group
bw
2
1 47
143 0
end_mutex_group
begin_mutex_group
bw
2
1 47
145 0
end_mutex_group
begin_mutex_group
bw
2
1 47
147 0
end_mutex_group
begin_mutex_group
bw
2
1 47
149 0
end_mutex_group
begin_mutex_group
bw
2
1 48
3 0
end_mutex_group
begin_mutex_group
bw
2
1 48
5 0
end_mutex_group
begin_mutex_group
bw
2
1 48
7 0
end_mutex_group
begin_mutex_group
bw
2
1 48
9 0
end_mutex_group
begin_mutex_group
bw
2
1 48
11 0
end_mutex_group
begin_mutex_group
bw
2
1 48
13 0
end_mutex_group
begin_mutex_group
bw
2
1 48
15 0
end_mutex_group
begin_mutex_group
bw
2
1 48
17 0
end_mutex_group
begin_mutex_group
bw
2
1 48
19 0
end_mutex_group
begin_mutex_group
bw
2
1 48
21 0
end_mutex_group
begin_mutex_group
bw
2
1 48
23 0
end_mutex_group
begin_mutex_group
bw
2
1 48
25 0
end_mutex_group
begin_mutex_group
bw
2
1 48
27 0
end_mutex_group
begin_mutex_group
bw
2
1 48
29 0
end_mutex_group
begin_mutex_group
bw
2
1 48
31 0
end_mutex_group
begin_mutex_group
bw
2
1 48
33 0
end_mutex_group
begin_mutex_group
bw
2
1 48
35 0
end_mutex_group
begin_mutex_group
bw
2
1 48
37 0
end_mutex_group
begin_mutex_group
bw
2
1 48
39 0
end_mutex_group
begin_mutex_group
bw
2
1 48
41 0
end_mutex_group
begin_mutex_group
bw
2
1 48
43 0
end_mutex_group
begin_mutex_group
bw
2
1 48
45 0
end_mutex_group
begin_mutex_group
bw
2
1 48
47 0
end_mutex_group
begin_mutex_group
bw
2
1 48
49 0
end_mutex_group
begin_mutex_group
bw
2
1 48
51 0
end_mutex_group
begin_mutex_group
bw
2
1 48
53 0
end_mutex_group
begin_mutex_group
bw
2
1 48
55 0
end_mutex_group
begin_mutex_group
bw
2
1 48
57 0
end_mutex_group
begin_mutex_group
bw
2
1 48
59 0
end_mutex_group
begin_mutex_group
bw
2
1 48
61 0
end_mutex_group
begin_mutex_group
bw
2
1 48
63 0
end_mutex_group
begin_mutex_group
bw
2
1 48
65 0
end_mutex_group
begin_mutex_group
bw
2
1 48
67 0
end_mutex_group
begin_mutex_group
bw
2
1 48
69 0
end_mutex_group
begin_mutex_group
bw
2
1 48
71 0
end_mutex_group
begin_mutex_group
bw
2
1 48
73 0
end_mutex_group
begin_mutex_group
bw
2
1 48
75 0
end_mutex_group
begin_mutex_group
bw
2
1 48
77 0
end_mutex_group
begin_mutex_group
bw
2
1 48
79 0
end_mutex_group
begin_mutex_group
bw
2
1 48
81 0
end_mutex_group
begin_mutex_group
bw
2
1 48
83 0
end_mutex_group
begin_mutex_group
bw
2
1 48
85 0
end_mutex_group
begin_mutex_group
bw
2
1 48
87 0
end_mutex_group
begin_mutex_group
bw
2
1 48
89 0
end_mutex_group
begin_mutex_group
bw
2
1 48
91 0
end_mutex_group
begin_mutex_group
bw
2
1 48
93 0
end_mutex_group
begin_mutex_group
bw
2
1 48
95 0
end_mutex_group
begin_mutex_group
bw
2
1 48
97 0
end_mutex_group
begin_mutex_group
bw
2
1 48
99 0
end_mutex_group
begin_mutex_group
bw
2
1 48
101 0
end_mutex_group
begin_mutex_group
bw
2
1 48
103 0
end_mutex_group
begin_mutex_group
bw
2
1 48
105 0
end_mutex_group
begin_mutex_group
bw
2
1 48
107 0
end_mutex_group
begin_mutex_group
bw
2
1 48
109 0
end_mutex_group
begin_mutex_group
bw
2
1 48
111 0
end_mutex_group
begin_mutex_group
bw
2
1 48
113 0
end_mutex_group
begin_mutex_group
bw
2
1 48
115 0
end_mutex_group
begin_mutex_group
bw
2
1 48
117 0
end_mutex_group
begin_mutex_group
bw
2
1 48
119 0
end_mutex_group
begin_mutex_group
bw
2
1 48
121 0
end_mutex_group
begin_mutex_group
bw
2
1 48
123 0
end_mutex_group
begin_mutex_group
bw
2
1 48
125 0
end_mutex_group
begin_mutex_group
bw
2
1 48
127 0
end_mutex_group
begin_mutex_group
bw
2
1 48
129 0
end_mutex_group
begin_mutex_group
bw
2
1 48
131 0
end_mutex_group
begin_mutex_group
bw
2
1 48
133 0
end_mutex_group
begin_mutex_group
bw
2
1 48
135 0
end_mutex_group
begin_mutex_group
bw
2
1 48
137 0
end_mutex_group
begin_mutex_group
bw
2
1 48
139 0
end_mutex_group
begin_mutex_group
bw
2
1 48
141 0
end_mutex_group
begin_mutex_group
bw
2
1 48
143 0
end_mutex_group
begin_mutex_group
bw
2
1 48
145 0
end_mutex_group
begin_mutex_group
bw
2
1 48
147 0
end_mutex_group
begin_mutex_group
bw
2
1 48
149 0
end_mutex_group
begin_mutex_group
bw
2
1 49
3 0
end_mutex_group
begin_mutex_group
bw
2
1 49
5 0
end_mutex_group
begin_mutex_group
bw
2
1 49
7 0
end_mutex_group
begin_mutex_group
bw
2
1 49
9 0
end_mutex_group
begin_mutex_group
bw
2
1 49
11 0
end_mutex_group
begin_mutex_group
bw
2
1 49
13 0
end_mutex_group
begin_mutex_group
bw
2
1 49
15 0
end_mutex_group
begin_mutex_group
bw
2
1 49
17 0
end_mutex_group
begin_mutex_group
bw
2
1 49
19 0
end_mutex_group
begin_mutex_group
bw
2
1 49
21 0
end_mutex_group
begin_mutex_group
bw
2
1 49
23 0
end_mutex_group
begin_mutex_group
bw
2
1 49
25 0
end_mutex_group
begin_mutex_group
bw
2
1 49
27 0
end_mutex_group
begin_mutex_group
bw
2
1 49
29 0
end_mutex_group
begin_mutex_group
bw
2
1 49
31 0
end_mutex_group
begin_mutex_group
bw
2
1 49
33 0
end_mutex_group
begin_mutex_group
bw
2
1 49
35 0
end_mutex_group
begin_mutex_group
bw
2
1 49
37 0
end_mutex_group
begin_mutex_group
bw
2
1 49
39 0
end_mutex_group
begin_mutex_group
bw
2
1 49
41 0
end_mutex_group
begin_mutex_group
bw
2
1 49
43 0
end_mutex_group
begin_mutex_group
bw
2
1 49
45 0
end_mutex_group
begin_mutex_group
bw
2
1 49
47 0
end_mutex_group
begin_mutex_group
bw
2
1 49
49 0
end_mutex_group
begin_mutex_group
bw
2
1 49
51 0
end_mutex_group
begin_mutex_group
bw
2
1 49
53 0
end_mutex_group
begin_mutex_group
bw
2
1 49
55 0
end_mutex_group
begin_mutex_group
bw
2
1 49
57 0
end_mutex_group
begin_mutex_group
bw
2
1 49
59 0
end_mutex_group
begin_mutex_group
bw
2
1 49
61 0
end_mutex_group
begin_mutex_group
bw
2
1 49
63 0
end_mutex_group
begin_mutex_group
bw
2
1 49
65 0
end_mutex_group
begin_mutex_group
bw
2
1 49
67 0
end_mutex_group
begin_mutex_group
bw
2
1 49
69 0
end_mutex_group
begin_mutex_group
bw
2
1 49
71 0
end_mutex_group
begin_mutex_group
bw
2
1 49
73 0
end_mutex_group
begin_mutex_group
bw
2
1 49
75 0
end_mutex_group
begin_mutex_group
bw
2
1 49
77 0
end_mutex_group
begin_mutex_group
bw
2
1 49
79 0
end_mutex_group
begin_mutex_group
bw
2
1 49
81 0
end_mutex_group
begin_mutex_group
bw
2
1 49
83 0
end_mutex_group
begin_mutex_group
bw
2
1 49
85 0
end_mutex_group
begin_mutex_group
bw
2
1 49
87 0
end_mutex_group
begin_mutex_group
bw
2
1 49
89 0
end_mutex_group
begin_mutex_group
bw
2
1 49
91 0
end_mutex_group
begin_mutex_group
bw
2
1 49
93 0
end_mutex_group
begin_mutex_group
bw
2
1 49
95 0
end_mutex_group
begin_mutex_group
bw
2
1 49
97 0
end_mutex_group
begin_mutex_group
bw
2
1 49
99 0
end_mutex_group
begin_mutex_group
bw
2
1 49
101 0
end_mutex_group
begin_mutex_group
bw
2
1 49
103 0
end_mutex_group
begin_mutex_group
bw
2
1 49
105 0
end_mutex_group
begin_mutex_group
bw
2
1 49
107 0
end_mutex_group
begin_mutex_group
bw
2
1 49
109 0
end_mutex_group
begin_mutex_group
bw
2
1 49
111 0
end_mutex_group
begin_mutex_group
bw
2
1 49
113 0
end_mutex_group
begin_mutex_group
bw
2
1 49
115 0
end_mutex_group
begin_mutex_group
bw
2
1 49
117 0
end_mutex_group
begin_mutex_group
bw
2
1 49
119 0
end_mutex_group
begin_mutex_group
bw
2
1 49
121 0
end_mutex_group
begin_mutex_group
bw
2
1 49
123 0
end_mutex_group
begin_mutex_group
bw
2
1 49
125 0
end_mutex_group
begin_mutex_group
bw
2
1 49
127 0
end_mutex_group
begin_mutex_group
bw
2
1 49
129 0
end_mutex_group
begin_mutex_group
bw
2
1 49
131 0
end_mutex_group
begin_mutex_group
bw
2
1 49
133 0
end_mutex_group
begin_mutex_group
bw
2
1 49
135 0
end_mutex_group
begin_mutex_group
bw
2
1 49
137 0
end_mutex_group
begin_mutex_group
bw
2
1 49
139 0
end_mutex_group
begin_mutex_group
bw
2
1 49
141 0
end_mutex_group
begin_mutex_group
bw
2
1 49
143 0
end_mutex_group
begin_mutex_group
bw
2
1 49
145 0
end_mutex_group
begin_mutex_group
bw
2
1 49
147 0
end_mutex_group
begin_mutex_group
bw
2
1 49
149 0
end_mutex_group
begin_mutex_group
bw
2
1 50
3 0
end_mutex_group
begin_mutex_group
bw
2
1 50
5 0
end_mutex_group
begin_mutex_group
bw
2
1 50
7 0
end_mutex_group
begin_mutex_group
bw
2
1 50
9 0
end_mutex_group
begin_mutex_group
bw
2
1 50
11 0
end_mutex_group
begin_mutex_group
bw
2
1 50
13 0
end_mutex_group
begin_mutex_group
bw
2
1 50
15 0
end_mutex_group
begin_mutex_group
bw
2
1 50
17 0
end_mutex_group
begin_mutex_group
bw
2
1 50
19 0
end_mutex_group
begin_mutex_group
bw
2
1 50
21 0
end_mutex_group
begin_mutex_group
bw
2
1 50
23 0
end_mutex_group
begin_mutex_group
bw
2
1 50
25 0
end_mutex_group
begin_mutex_group
bw
2
1 50
27 0
end_mutex_group
begin_mutex_group
bw
2
1 50
29 0
end_mutex_group
begin_mutex_group
bw
2
1 50
31 0
end_mutex_group
begin_mutex_group
bw
2
1 50
33 0
end_mutex_group
begin_mutex_group
bw
2
1 50
35 0
end_mutex_group
begin_mutex_group
bw
2
1 50
37 0
end_mutex_group
begin_mutex_group
bw
2
1 50
39 0
end_mutex_group
begin_mutex_group
bw
2
1 50
41 0
end_mutex_group
begin_mutex_group
bw
2
1 50
43 0
end_mutex_group
begin_mutex_group
bw
2
1 50
45 0
end_mutex_group
begin_mutex_group
bw
2
1 50
47 0
end_mutex_group
begin_mutex_group
bw
2
1 50
49 0
end_mutex_group
begin_mutex_group
bw
2
1 50
51 0
end_mutex_group
begin_mutex_group
bw
2
1 50
53 0
end_mutex_group
begin_mutex_group
bw
2
1 50
55 0
end_mutex_group
begin_mutex_group
bw
2
1 50
57 0
end_mutex_group
begin_mutex_group
bw
2
1 50
59 0
end_mutex_group
begin_mutex_group
bw
2
1 50
61 0
end_mutex_group
begin_mutex_group
bw
2
1 50
63 0
end_mutex_group
begin_mutex_group
bw
2
1 50
65 0
end_mutex_group
begin_mutex_group
bw
2
1 50
67 0
end_mutex_group
begin_mutex_group
bw
2
1 50
69 0
end_mutex_group
begin_mutex_group
bw
2
1 50
71 0
end_mutex_group
begin_mutex_group
bw
2
1 50
73 0
end_mutex_group
begin_mutex_group
bw
2
1 50
75 0
end_mutex_group
begin_mutex_group
bw
2
1 50
77 0
end_mutex_group
begin_mutex_group
bw
2
1 50
79 0
end_mutex_group
begin_mutex_group
bw
2
1 50
81 0
end_mutex_group
begin_mutex_group
bw
2
1 50
83 0
end_mutex_group
begin_mutex_group
bw
2
1 50
85 0
end_mutex_group
begin_mutex_group
bw
2
1 50
87 0
end_mutex_group
begin_mutex_group
bw
2
1 50
89 0
end_mutex_group
begin_mutex_group
bw
2
1 50
91 0
end_mutex_group
begin_mutex_group
bw
2
1 50
93 0
end_mutex_group
begin_mutex_group
bw
2
1 50
95 0
end_mutex_group
begin_mutex_group
bw
2
1 50
97 0
end_mutex_group
begin_mutex_group
bw
2
1 50
99 0
end_mutex_group
begin_mutex_group
bw
2
1 50
101 0
end_mutex_group
begin_mutex_group
bw
2
1 50
103 0
end_mutex_group
begin_mutex_group
bw
2
1 50
105 0
end_mutex_group
begin_mutex_group
bw
2
1 50
107 0
end_mutex_group
begin_mutex_group
bw
2
1 50
109 0
end_mutex_group
begin_mutex_group
bw
2
1 50
111 0
end_mutex_group
begin_mutex_group
bw
2
1 50
113 0
end_mutex_group
begin_mutex_group
bw
2
1 50
115 0
end_mutex_group
begin_mutex_group
bw
2
1 50
117 0
end_mutex_group
begin_mutex_group
bw
2
1 50
119 0
end_mutex_group
begin_mutex_group
bw
2
1 50
121 0
end_mutex_group
begin_mutex_group
bw
2
1 50
123 0
end_mutex_group
begin_mutex_group
bw
2
1 50
125 0
end_mutex_group
begin_mutex_group
bw
2
1 50
127 0
end_mutex_group
begin_mutex_group
bw
2
1 50
129 0
end_mutex_group
begin_mutex_group
bw
2
1 50
131 0
end_mutex_group
begin_mutex_group
bw
2
1 50
133 0
end_mutex_group
begin_mutex_group
bw
2
1 50
135 0
end_mutex_group
begin_mutex_group
bw
2
1 50
137 0
end_mutex_group
begin_mutex_group
bw
2
1 50
139 0
end_mutex_group
begin_mutex_group
bw
2
1 50
141 0
end_mutex_group
begin_mutex_group
bw
2
1 50
143 0
end_mutex_group
begin_mutex_group
bw
2
1 50
145 0
end_mutex_group
begin_mutex_group
bw
2
1 50
147 0
end_mutex_group
begin_mutex_group
bw
2
1 50
149 0
end_mutex_group
begin_mutex_group
bw
2
1 51
3 0
end_mutex_group
begin_mutex_group
bw
2
1 51
5 0
end_mutex_group
begin_mutex_group
bw
2
1 51
7 0
end_mutex_group
begin_mutex_group
bw
2
1 51
9 0
end_mutex_group
begin_mutex_group
bw
2
1 51
11 0
end_mutex_group
begin_mutex_group
bw
2
1 51
13 0
end_mutex_group
begin_mutex_group
bw
2
1 51
15 0
end_mutex_group
begin_mutex_group
bw
2
1 51
17 0
end_mutex_group
begin_mutex_group
bw
2
1 51
19 0
end_mutex_group
begin_mutex_group
bw
2
1 51
21 0
end_mutex_group
begin_mutex_group
bw
2
1 51
23 0
end_mutex_group
begin_mutex_group
bw
2
1 51
25 0
end_mutex_group
begin_mutex_group
bw
2
1 51
27 0
end_mutex_group
begin_mutex_group
bw
2
1 51
29 0
end_mutex_group
begin_mutex_group
bw
2
1 51
31 0
end_mutex_group
begin_mutex_group
bw
2
1 51
33 0
end_mutex_group
begin_mutex_group
bw
2
1 51
35 0
end_mutex_group
begin_mutex_group
bw
2
1 51
37 0
end_mutex_group
begin_mutex_group
bw
2
1 51
39 0
end_mutex_group
begin_mutex_group
bw
2
1 51
41 0
end_mutex_group
begin_mutex_group
bw
2
1 51
43 0
end_mutex_group
begin_mutex_group
bw
2
1 51
45 0
end_mutex_group
begin_mutex_group
bw
2
1 51
47 0
end_mutex_group
begin_mutex_group
bw
2
1 51
49 0
end_mutex_group
begin_mutex_group
bw
2
1 51
51 0
end_mutex_group
begin_mutex_group
bw
2
1 51
53 0
end_mutex_group
begin_mutex_group
bw
2
1 51
55 0
end_mutex_group
begin_mutex_group
bw
2
1 51
57 0
end_mutex_group
begin_mutex_group
bw
2
1 51
59 0
end_mutex_group
begin_mutex_group
bw
2
1 51
61 0
end_mutex_group
begin_mutex_group
bw
2
1 51
63 0
end_mutex_group
begin_mutex_group
bw
2
1 51
65 0
end_mutex_group
begin_mutex_group
bw
2
1 51
67 0
end_mutex_group
begin_mutex_group
bw
2
1 51
69 0
end_mutex_group
begin_mutex_group
bw
2
1 51
71 0
end_mutex_group
begin_mutex_group
bw
2
1 51
73 0
end_mutex_group
begin_mutex_group
bw
2
1 51
75 0
end_mutex_group
begin_mutex_group
bw
2
1 51
77 0
end_mutex_group
begin_mutex_group
bw
2
1 51
79 0
end_mutex_group
begin_mutex_group
bw
2
1 51
81 0
end_mutex_group
begin_mutex_group
bw
2
1 51
83 0
end_mutex_group
begin_mutex_group
bw
2
1 51
85 0
end_mutex_group
begin_mutex_group
bw
2
1 51
87 0
end_mutex_group
begin_mutex_group
bw
2
1 51
89 0
end_mutex_group
begin_mutex_group
bw
2
1 51
91 0
end_mutex_group
begin_mutex_group
bw
2
1 51
93 0
end_mutex_group
begin_mutex_group
bw
2
1 51
95 0
end_mutex_group
begin_mutex_group
bw
2
1 51
97 0
end_mutex_group
begin_mutex_group
bw
2
1 51
99 0
end_mutex_group
begin_mutex_group
bw
2
1 51
101 0
end_mutex_group
begin_mutex_group
bw
2
1 51
103 0
end_mutex_group
begin_mutex_group
bw
2
1 51
105 0
end_mutex_group
begin_mutex_group
bw
2
1 51
107 0
end_mutex_group
begin_mutex_group
bw
2
1 51
109 0
end_mutex_group
begin_mutex_group
bw
2
1 51
111 0
end_mutex_group
begin_mutex_group
bw
2
1 51
113 0
end_mutex_group
begin_mutex_group
bw
2
1 51
115 0
end_mutex_group
begin_mutex_group
bw
2
1 51
117 0
end_mutex_group
begin_mutex_group
bw
2
1 51
119 0
end_mutex_group
begin_mutex_group
bw
2
1 51
121 0
end_mutex_group
begin_mutex_group
bw
2
1 51
123 0
end_mutex_group
begin_mutex_group
bw
2
1 51
125 0
end_mutex_group
begin_mutex_group
bw
2
1 51
127 0
end_mutex_group
begin_mutex_group
bw
2
1 51
129 0
end_mutex_group
begin_mutex_group
bw
2
1 51
131 0
end_mutex_group
begin_mutex_group
bw
2
1 51
133 0
end_mutex_group
begin_mutex_group
bw
2
1 51
135 0
end_mutex_group
begin_mutex_group
bw
2
1 51
137 0
end_mutex_group
begin_mutex_group
bw
2
1 51
139 0
end_mutex_group
begin_mutex_group
bw
2
1 51
141 0
end_mutex_group
begin_mutex_group
bw
2
1 51
143 0
end_mutex_group
begin_mutex_group
bw
2
1 51
145 0
end_mutex_group
begin_mutex_group
bw
2
1 51
147 0
end_mutex_group
begin_mutex_group
bw
2
1 51
149 0
end_mutex_group
begin_mutex_group
bw
2
1 52
3 0
end_mutex_group
begin_mutex_group
bw
2
1 52
5 0
end_mutex_group
begin_mutex_group
bw
2
1 52
7 0
end_mutex_group
begin_mutex_group
bw
2
1 52
9 0
end_mutex_group
begin_mutex_group
bw
2
1 52
11 0
end_mutex_group
begin_mutex_group
bw
2
1 52
13 0
end_mutex_group
begin_mutex_group
bw
2
1 52
15 0
end_mutex_group
begin_mutex_group
bw
2
1 52
17 0
end_mutex_group
begin_mutex_group
bw
2
1 52
19 0
end_mutex_group
begin_mutex_group
bw
2
1 52
21 0
end_mutex_group
begin_mutex_group
bw
2
1 52
23 0
end_mutex_group
begin_mutex_group
bw
2
1 52
25 0
end_mutex_group
begin_mutex_group
bw
2
1 52
27 0
end_mutex_group
begin_mutex_group
bw
2
1 52
29 0
end_mutex_group
begin_mutex_group
bw
2
1 52
31 0
end_mutex_group
begin_mutex_group
bw
2
1 52
33 0
end_mutex_group
begin_mutex_group
bw
2
1 52
35 0
end_mutex_group
begin_mutex_group
bw
2
1 52
37 0
end_mutex_group
begin_mutex_group
bw
2
1 52
39 0
end_mutex_group
begin_mutex_group
bw
2
1 52
41 0
end_mutex_group
begin_mutex_group
bw
2
1 52
43 0
end_mutex_group
begin_mutex_group
bw
2
1 52
45 0
end_mutex_group
begin_mutex_group
bw
2
1 52
47 0
end_mutex_group
begin_mutex_group
bw
2
1 52
49 0
end_mutex_group
begin_mutex_group
bw
2
1 52
51 0
end_mutex_group
begin_mutex_group
bw
2
1 52
53 0
end_mutex_group
begin_mutex_group
bw
2
1 52
55 0
end_mutex_group
begin_mutex_group
bw
2
1 52
57 0
end_mutex_group
begin_mutex_group
bw
2
1 52
59 0
end_mutex_group
begin_mutex_group
bw
2
1 52
61 0
end_mutex_group
begin_mutex_group
bw
2
1 52
63 0
end_mutex_group
begin_mutex_group
bw
2
1 52
65 0
end_mutex_group
begin_mutex_group
bw
2
1 52
67 0
end_mutex_group
begin_mutex_group
bw
2
1 52
69 0
end_mutex_group
begin_mutex_group
bw
2
1 52
71 0
end_mutex_group
begin_mutex_group
bw
2
1 52
73 0
end_mutex_group
begin_mutex_group
bw
2
1 52
75 0
end_mutex_group
begin_mutex_group
bw
2
1 52
77 0
end_mutex_group
begin_mutex_group
bw
2
1 52
79 0
end_mutex_group
begin_mutex_group
bw
2
1 52
81 0
end_mutex_group
begin_mutex_group
bw
2
1 52
83 0
end_mutex_group
begin_mutex_group
bw
2
1 52
85 0
end_mutex_group
begin_mutex_group
bw
2
1 52
87 0
end_mutex_group
begin_mutex_group
bw
2
1 52
89 0
end_mutex_group
begin_mutex_group
bw
2
1 52
91 0
end_mutex_group
begin_mutex_group
bw
2
1 52
93 0
end_mutex_group
begin_mutex_group
bw
2
1 52
95 0
end_mutex_group
begin_mutex_group
bw
2
1 52
97 0
end_mutex_group
begin_mutex_group
bw
2
1 52
99 0
end_mutex_group
begin_mutex_group
bw
2
1 52
101 0
end_mutex_group
begin_mutex_group
bw
2
1 52
103 0
end_mutex_group
begin_mutex_group
bw
2
1 52
105 0
end_mutex_group
begin_mutex_group
bw
2
1 52
107 0
end_mutex_group
begin_mutex_group
bw
2
1 52
109 0
end_mutex_group
begin_mutex_group
bw
2
1 52
111 0
end_mutex_group
begin_mutex_group
bw
2
1 52
113 0
end_mutex_group
begin_mutex_group
bw
2
1 52
115 0
end_mutex_group
begin_mutex_group
bw
2
1 52
117 0
end_mutex_group
begin_mutex_group
bw
2
1 52
119 0
end_mutex_group
begin_mutex_group
bw
2
1 52
121 0
end_mutex_group
begin_mutex_group
bw
2
1 52
123 0
end_mutex_group
begin_mutex_group
bw
2
1 52
125 0
end_mutex_group
begin_mutex_group
bw
2
1 52
127 0
end_mutex_group
begin_mutex_group
bw
2
1 52
129 0
end_mutex_group
begin_mutex_group
bw
2
1 52
131 0
end_mutex_group
begin_mutex_group
bw
2
1 52
133 0
end_mutex_group
begin_mutex_group
bw
2
1 52
135 0
end_mutex_group
begin_mutex_group
bw
2
1 52
137 0
end_mutex_group
begin_mutex_group
bw
2
1 52
139 0
end_mutex_group
begin_mutex_group
bw
2
1 52
141 0
end_mutex_group
begin_mutex_group
bw
2
1 52
143 0
end_mutex_group
begin_mutex_group
bw
2
1 52
145 0
end_mutex_group
begin_mutex_group
bw
2
1 52
147 0
end_mutex_group
begin_mutex_group
bw
2
1 52
149 0
end_mutex_group
begin_mutex_group
bw
2
1 53
3 0
end_mutex_group
begin_mutex_group
bw
2
1 53
5 0
end_mutex_group
begin_mutex_group
bw
2
1 53
7 0
end_mutex_group
begin_mutex_group
bw
2
1 53
9 0
end_mutex_group
begin_mutex_group
bw
2
1 53
11 0
end_mutex_group
begin_mutex_group
bw
2
1 53
13 0
end_mutex_group
begin_mutex_group
bw
2
1 53
15 0
end_mutex_group
begin_mutex_group
bw
2
1 53
17 0
end_mutex_group
begin_mutex_group
bw
2
1 53
19 0
end_mutex_group
begin_mutex_group
bw
2
1 53
21 0
end_mutex_group
begin_mutex_group
bw
2
1 53
23 0
end_mutex_group
begin_mutex_group
bw
2
1 53
25 0
end_mutex_group
begin_mutex_group
bw
2
1 53
27 0
end_mutex_group
begin_mutex_group
bw
2
1 53
29 0
end_mutex_group
begin_mutex_group
bw
2
1 53
31 0
end_mutex_group
begin_mutex_group
bw
2
1 53
33 0
end_mutex_group
begin_mutex_group
bw
2
1 53
35 0
end_mutex_group
begin_mutex_group
bw
2
1 53
37 0
end_mutex_group
begin_mutex_group
bw
2
1 53
39 0
end_mutex_group
begin_mutex_group
bw
2
1 53
41 0
end_mutex_group
begin_mutex_group
bw
2
1 53
43 0
end_mutex_group
begin_mutex_group
bw
2
1 53
45 0
end_mutex_group
begin_mutex_group
bw
2
1 53
47 0
end_mutex_group
begin_mutex_group
bw
2
1 53
49 0
end_mutex_group
begin_mutex_group
bw
2
1 53
51 0
end_mutex_group
begin_mutex_group
bw
2
1 53
53 0
end_mutex_group
begin_mutex_group
bw
2
1 53
55 0
end_mutex_group
begin_mutex_group
bw
2
1 53
57 0
end_mutex_group
begin_mutex_group
bw
2
1 53
59 0
end_mutex_group
begin_mutex_group
bw
2
1 53
61 0
end_mutex_group
begin_mutex_group
bw
2
1 53
63 0
end_mutex_group
begin_mutex_group
bw
2
1 53
65 0
end_mutex_group
begin_mutex_group
bw
2
1 53
67 0
end_mutex_group
begin_mutex_group
bw
2
1 53
69 0
end_mutex_group
begin_mutex_group
bw
2
1 53
71 0
end_mutex_group
begin_mutex_group
bw
2
1 53
73 0
end_mutex_group
begin_mutex_group
bw
2
1 53
75 0
end_mutex_group
begin_mutex_group
bw
2
1 53
77 0
end_mutex_group
begin_mutex_group
bw
2
1 53
79 0
end_mutex_group
begin_mutex_group
bw
2
1 53
81 0
end_mutex_group
begin_mutex_group
bw
2
1 53
83 0
end_mutex_group
begin_mutex_group
bw
2
1 53
85 0
end_mutex_group
begin_mutex_group
bw
2
1 53
87 0
end_mutex_group
begin_mutex_group
bw
2
1 53
89 0
end_mutex_group
begin_mutex_group
bw
2
1 53
91 0
end_mutex_group
begin_mutex_group
bw
2
1 53
93 0
end_mutex_group
begin_mutex_group
bw
2
1 53
95 0
end_mutex_group
begin_mutex_group
bw
2
1 53
97 0
end_mutex_group
begin_mutex_group
bw
2
1 53
99 0
end_mutex_group
begin_mutex_group
bw
2
1 53
101 0
end_mutex_group
begin_mutex_group
bw
2
1 53
103 0
end_mutex_group
begin_mutex_group
bw
2
1 53
105 0
end_mutex_group
begin_mutex_group
bw
2
1 53
107 0
end_mutex_group
begin_mutex_group
bw
2
1 53
109 0
end_mutex_group
begin_mutex_group
bw
2
1 53
111 0
end_mutex_group
begin_mutex_group
bw
2
1 53
113 0
end_mutex_group
begin_mutex_group
bw
2
1 53
115 0
end_mutex_group
begin_mutex_group
bw
2
1 53
117 0
end_mutex_group
begin_mutex_group
bw
2
1 53
119 0
end_mutex_group
begin_mutex_group
bw
2
1 53
121 0
end_mutex_group
begin_mutex_group
bw
2
1 53
123 0
end_mutex_group
begin_mutex_group
bw
2
1 53
125 0
end_mutex_group
begin_mutex_group
bw
2
1 53
127 0
end_mutex_group
begin_mutex_group
bw
2
1 53
129 0
end_mutex_group
begin_mutex_group
bw
2
1 53
131 0
end_mutex_group
begin_mutex_group
bw
2
1 53
133 0
end_mutex_group
begin_mutex_group
bw
2
1 53
135 0
end_mutex_group
begin_mutex_group
bw
2
1 53
137 0
end_mutex_group
begin_mutex_group
bw
2
1 53
139 0
end_mutex_group
begin_mutex_group
bw
2
1 53
141 0
end_mutex_group
begin_mutex_group
bw
2
1 53
143 0
end_mutex_group
begin_mutex_group
bw
2
1 53
145 0
end_mutex_group
begin_mutex_group
bw
2
1 53
147 0
end_mutex_group
begin_mutex_group
bw
2
1 53
149 0
end_mutex_group
begin_mutex_group
bw
2
1 54
3 0
end_mutex_group
begin_mutex_group
bw
2
1 54
5 0
end_mutex_group
begin_mutex_group
bw
2
1 54
7 0
end_mutex_group
begin_mutex_group
bw
2
1 54
9 0
end_mutex_group
begin_mutex_group
bw
2
1 54
11 0
end_mutex_group
begin_mutex_group
bw
2
1 54
13 0
end_mutex_group
begin_mutex_group
bw
2
1 54
15 0
end_mutex_group
begin_mutex_group
bw
2
1 54
17 0
end_mutex_group
begin_mutex_group
bw
2
1 54
19 0
end_mutex_group
begin_mutex_group
bw
2
1 54
21 0
end_mutex_group
begin_mutex_group
bw
2
1 54
23 0
end_mutex_group
begin_mutex_group
bw
2
1 54
25 0
end_mutex_group
begin_mutex_group
bw
2
1 54
27 0
end_mutex_group
begin_mutex_group
bw
2
1 54
29 0
end_mutex_group
begin_mutex_group
bw
2
1 54
31 0
end_mutex_group
begin_mutex_group
bw
2
1 54
33 0
end_mutex_group
begin_mutex_group
bw
2
1 54
35 0
end_mutex_group
begin_mutex_group
bw
2
1 54
37 0
end_mutex_group
begin_mutex_group
bw
2
1 54
39 0
end_mutex_group
begin_mutex_group
bw
2
1 54
41 0
end_mutex_group
begin_mutex_group
bw
2
1 54
43 0
end_mutex_group
begin_mutex_group
bw
2
1 54
45 0
end_mutex_group
begin_mutex_group
bw
2
1 54
47 0
end_mutex_group
begin_mutex_group
bw
2
1 54
49 0
end_mutex_group
begin_mutex_group
bw
2
1 54
51 0
end_mutex_group
begin_mutex_group
bw
2
1 54
53 0
end_mutex_group
begin_mutex_group
bw
2
1 54
55 0
end_mutex_group
begin_mutex_group
bw
2
1 54
57 0
end_mutex_group
begin_mutex_group
bw
2
1 54
59 0
end_mutex_group
begin_mutex_group
bw
2
1 54
61 0
end_mutex_group
begin_mutex_group
bw
2
1 54
63 0
end_mutex_group
begin_mutex_group
bw
2
1 54
65 0
end_mutex_group
begin_mutex_group
bw
2
1 54
67 0
end_mutex_group
begin_mutex_group
bw
2
1 54
69 0
end_mutex_group
begin_mutex_group
bw
2
1 54
71 0
end_mutex_group
begin_mutex_group
bw
2
1 54
73 0
end_mutex_group
begin_mutex_group
bw
2
1 54
75 0
end_mutex_group
begin_mutex_group
bw
2
1 54
77 0
end_mutex_group
begin_mutex_group
bw
2
1 54
79 0
end_mutex_group
begin_mutex_group
bw
2
1 54
81 0
end_mutex_group
begin_mutex_group
bw
2
1 54
83 0
end_mutex_group
begin_mutex_group
bw
2
1 54
85 0
end_mutex_group
begin_mutex_group
bw
2
1 54
87 0
end_mutex_group
begin_mutex_group
bw
2
1 54
89 0
end_mutex_group
begin_mutex_group
bw
2
1 54
91 0
end_mutex_group
begin_mutex_group
bw
2
1 54
93 0
end_mutex_group
begin_mutex_group
bw
2
1 54
95 0
end_mutex_group
begin_mutex_group
bw
2
1 54
97 0
end_mutex_group
begin_mutex_group
bw
2
1 54
99 0
end_mutex_group
begin_mutex_group
bw
2
1 54
101 0
end_mutex_group
begin_mutex_group
bw
2
1 54
103 0
end_mutex_group
begin_mutex_group
bw
2
1 54
105 0
end_mutex_group
begin_mutex_group
bw
2
1 54
107 0
end_mutex_group
begin_mutex_group
bw
2
1 54
109 0
end_mutex_group
begin_mutex_group
bw
2
1 54
111 0
end_mutex_group
begin_mutex_group
bw
2
1 54
113 0
end_mutex_group
begin_mutex_group
bw
2
1 54
115 0
end_mutex_group
begin_mutex_group
bw
2
1 54
117 0
end_mutex_group
begin_mutex_group
bw
2
1 54
119 0
end_mutex_group
begin_mutex_group
bw
2
1 54
121 0
end_mutex_group
begin_mutex_group
bw
2
1 54
123 0
end_mutex_group
begin_mutex_group
bw
2
1 54
125 0
end_mutex_group
begin_mutex_group
bw
2
1 54
127 0
end_mutex_group
begin_mutex_group
bw
2
1 54
129 0
end_mutex_group
begin_mutex_group
bw
2
1 54
131 0
end_mutex_group
begin_mutex_group
bw
2
1 54
133 0
end_mutex_group
begin_mutex_group
bw
2
1 54
135 0
end_mutex_group
begin_mutex_group
bw
2
1 54
137 0
end_mutex_group
begin_mutex_group
bw
2
1 54
139 0
end_mutex_group
begin_mutex_group
bw
2
1 54
141 0
end_mutex_group
begin_mutex_group
bw
2
1 54
143 0
end_mutex_group
begin_mutex_group
bw
2
1 54
145 0
end_mutex_group
begin_mutex_group
bw
2
1 54
147 0
end_mutex_group
begin_mutex_group
bw
2
1 54
149 0
end_mutex_group
begin_mutex_group
bw
2
1 55
3 0
end_mutex_group
begin_mutex_group
bw
2
1 55
5 0
end_mutex_group
begin_mutex_group
bw
2
1 55
7 0
end_mutex_group
begin_mutex_group
bw
2
1 55
9 0
end_mutex_group
begin_mutex_group
bw
2
1 55
11 0
end_mutex_group
begin_mutex_group
bw
2
1 55
13 0
end_mutex_group
begin_mutex_group
bw
2
1 55
15 0
end_mutex_group
begin_mutex_group
bw
2
1 55
17 0
end_mutex_group
begin_mutex_group
bw
2
1 55
19 0
end_mutex_group
begin_mutex_group
bw
2
1 55
21 0
end_mutex_group
begin_mutex_group
bw
2
1 55
23 0
end_mutex_group
begin_mutex_group
bw
2
1 55
25 0
end_mutex_group
begin_mutex_group
bw
2
1 55
27 0
end_mutex_group
begin_mutex_group
bw
2
1 55
29 0
end_mutex_group
begin_mutex_group
bw
2
1 55
31 0
end_mutex_group
begin_mutex_group
bw
2
1 55
33 0
end_mutex_group
begin_mutex_group
bw
2
1 55
35 0
end_mutex_group
begin_mutex_group
bw
2
1 55
37 0
end_mutex_group
begin_mutex_group
bw
2
1 55
39 0
end_mutex_group
begin_mutex_group
bw
2
1 55
41 0
end_mutex_group
begin_mutex_group
bw
2
1 55
43 0
end_mutex_group
begin_mutex_group
bw
2
1 55
45 0
end_mutex_group
begin_mutex_group
bw
2
1 55
47 0
end_mutex_group
begin_mutex_group
bw
2
1 55
49 0
end_mutex_group
begin_mutex_group
bw
2
1 55
51 0
end_mutex_group
begin_mutex_group
bw
2
1 55
53 0
end_mutex_group
begin_mutex_group
bw
2
1 55
55 0
end_mutex_group
begin_mutex_group
bw
2
1 55
57 0
end_mutex_group
begin_mutex_group
bw
2
1 55
59 0
end_mutex_group
begin_mutex_group
bw
2
1 55
61 0
end_mutex_group
begin_mutex_group
bw
2
1 55
63 0
end_mutex_group
begin_mutex_group
bw
2
1 55
65 0
end_mutex_group
begin_mutex_group
bw
2
1 55
67 0
end_mutex_group
begin_mutex_group
bw
2
1 55
69 0
end_mutex_group
begin_mutex_group
bw
2
1 55
71 0
end_mutex_group
begin_mutex_group
bw
2
1 55
73 0
end_mutex_group
begin_mutex_group
bw
2
1 55
75 0
end_mutex_group
begin_mutex_group
bw
2
1 55
77 0
end_mutex_group
begin_mutex_group
bw
2
1 55
79 0
end_mutex_group
begin_mutex_group
bw
2
1 55
81 0
end_mutex_group
begin_mutex_group
bw
2
1 55
83 0
end_mutex_group
begin_mutex_group
bw
2
1 55
85 0
end_mutex_group
begin_mutex_group
bw
2
1 55
87 0
end_mutex_group
begin_mutex_group
bw
2
1 55
89 0
end_mutex_group
begin_mutex_group
bw
2
1 55
91 0
end_mutex_group
begin_mutex_group
bw
2
1 55
93 0
end_mutex_group
begin_mutex_group
bw
2
1 55
95 0
end_mutex_group
begin_mutex_group
bw
2
1 55
97 0
end_mutex_group
begin_mutex_group
bw
2
1 55
99 0
end_mutex_group
begin_mutex_group
bw
2
1 55
101 0
end_mutex_group
begin_mutex_group
bw
2
1 55
103 0
end_mutex_group
begin_mutex_group
bw
2
1 55
105 0
end_mutex_group
begin_mutex_group
bw
2
1 55
107 0
end_mutex_group
begin_mutex_group
bw
2
1 55
109 0
end_mutex_group
begin_mutex_group
bw
2
1 55
111 0
end_mutex_group
begin_mutex_group
bw
2
1 55
113 0
end_mutex_group
begin_mutex_group
bw
2
1 55
115 0
end_mutex_group
begin_mutex_group
bw
2
1 55
117 0
end_mutex_group
begin_mutex_group
bw
2
1 55
119 0
end_mutex_group
begin_mutex_group
bw
2
1 55
121 0
end_mutex_group
begin_mutex_group
bw
2
1 55
123 0
end_mutex_group
begin_mutex_group
bw
2
1 55
125 0
end_mutex_group
begin_mutex_group
bw
2
1 55
127 0
end_mutex_group
begin_mutex_group
bw
2
1 55
129 0
end_mutex_group
begin_mutex_group
bw
2
1 55
131 0
end_mutex_group
begin_mutex_group
bw
2
1 55
133 0
end_mutex_group
begin_mutex_group
bw
2
1 55
135 0
end_mutex_group
begin_mutex_group
bw
2
1 55
137 0
end_mutex_group
begin_mutex_group
bw
2
1 55
139 0
end_mutex_group
begin_mutex_group
bw
2
1 55
141 0
end_mutex_group
begin_mutex_group
bw
2
1 55
143 0
end_mutex_group
begin_mutex_group
bw
2
1 55
145 0
end_mutex_group
begin_mutex_group
bw
2
1 55
147 0
end_mutex_group
begin_mutex_group
bw
2
1 55
149 0
end_mutex_group
begin_mutex_group
bw
2
1 56
3 0
end_mutex_group
begin_mutex_group
bw
2
1 56
5 0
end_mutex_group
begin_mutex_group
bw
2
1 56
7 0
end_mutex_group
begin_mutex_group
bw
2
1 56
9 0
end_mutex_group
begin_mutex_group
bw
2
1 56
11 0
end_mutex_group
begin_mutex_group
bw
2
1 56
13 0
end_mutex_group
begin_mutex_group
bw
2
1 56
15 0
end_mutex_group
begin_mutex_group
bw
2
1 56
17 0
end_mutex_group
begin_mutex_group
bw
2
1 56
19 0
end_mutex_group
begin_mutex_group
bw
2
1 56
21 0
end_mutex_group
begin_mutex_group
bw
2
1 56
23 0
end_mutex_group
begin_mutex_group
bw
2
1 56
25 0
end_mutex_group
begin_mutex_group
bw
2
1 56
27 0
end_mutex_group
begin_mutex_group
bw
2
1 56
29 0
end_mutex_group
begin_mutex_group
bw
2
1 56
31 0
end_mutex_group
begin_mutex_group
bw
2
1 56
33 0
end_mutex_group
begin_mutex_group
bw
2
1 56
35 0
end_mutex_group
begin_mutex_group
bw
2
1 56
37 0
end_mutex_group
begin_mutex_group
bw
2
1 56
39 0
end_mutex_group
begin_mutex_group
bw
2
1 56
41 0
end_mutex_group
begin_mutex_group
bw
2
1 56
43 0
end_mutex_group
begin_mutex_group
bw
2
1 56
45 0
end_mutex_group
begin_mutex_group
bw
2
1 56
47 0
end_mutex_group
begin_mutex_group
bw
2
1 56
49 0
end_mutex_group
begin_mutex_group
bw
2
1 56
51 0
end_mutex_group
begin_mutex_group
bw
2
1 56
53 0
end_mutex_group
begin_mutex_group
bw
2
1 56
55 0
end_mutex_group
begin_mutex_group
bw
2
1 56
57 0
end_mutex_group
begin_mutex_group
bw
2
1 56
59 0
end_mutex_group
begin_mutex_group
bw
2
1 56
61 0
end_mutex_group
begin_mutex_group
bw
2
1 56
63 0
end_mutex_group
begin_mutex_group
bw
2
1 56
65 0
end_mutex_group
begin_mutex_group
bw
2
1 56
67 0
end_mutex_group
begin_mutex_group
bw
2
1 56
69 0
end_mutex_group
begin_mutex_group
bw
2
1 56
71 0
end_mutex_group
begin_mutex_group
bw
2
1 56
73 0
end_mutex_group
begin_mutex_group
bw
2
1 56
75 0
end_mutex_group
begin_mutex_group
bw
2
1 56
77 0
end_mutex_group
begin_mutex_group
bw
2
1 56
79 0
end_mutex_group
begin_mutex_group
bw
2
1 56
81 0
end_mutex_group
begin_mutex_group
bw
2
1 56
83 0
end_mutex_group
begin_mutex_group
bw
2
1 56
85 0
end_mutex_group
begin_mutex_group
bw
2
1 56
87 0
end_mutex_group
begin_mutex_group
bw
2
1 56
89 0
end_mutex_group
begin_mutex_group
bw
2
1 56
91 0
end_mutex_group
begin_mutex_group
bw
2
1 56
93 0
end_mutex_group
begin_mutex_group
bw
2
1 56
95 0
end_mutex_group
begin_mutex_group
bw
2
1 56
97 0
end_mutex_group
begin_mutex_group
bw
2
1 56
99 0
end_mutex_group
begin_mutex_group
bw
2
1 56
101 0
end_mutex_group
begin_mutex_group
bw
2
1 56
103 0
end_mutex_group
begin_mutex_group
bw
2
1 56
105 0
end_mutex_group
begin_mutex_group
bw
2
1 56
107 0
end_mutex_group
begin_mutex_group
bw
2
1 56
109 0
end_mutex_group
begin_mutex_group
bw
2
1 56
111 0
end_mutex_group
begin_mutex_group
bw
2
1 56
113 0
end_mutex_group
begin_mutex_group
bw
2
1 56
115 0
end_mutex_group
begin_mutex_group
bw
2
1 56
117 0
end_mutex_group
begin_mutex_group
bw
2
1 56
119 0
end_mutex_group
begin_mutex_group
bw
2
1 56
121 0
end_mutex_group
begin_mutex_group
bw
2
1 56
123 0
end_mutex_group
begin_mutex_group
bw
2
1 56
125 0
end_mutex_group
begin_mutex_group
bw
2
1 56
127 0
end_mutex_group
begin_mutex_group
bw
2
1 56
129 0
end_mutex_group
begin_mutex_group
bw
2
1 56
131 0
end_mutex_group
begin_mutex_group
bw
2
1 56
133 0
end_mutex_group
begin_mutex_group
bw
2
1 56
135 0
end_mutex_group
begin_mutex_group
bw
2
1 56
137 0
end_mutex_group
begin_mutex_group
bw
2
1 56
139 0
end_mutex_group
begin_mutex_group
bw
2
1 56
141 0
end_mutex_group
begin_mutex_group
bw
2
1 56
143 0
end_mutex_group
begin_mutex_group
bw
2
1 56
145 0
end_mutex_group
begin_mutex_group
bw
2
1 56
147 0
end_mutex_group
begin_mutex_group
bw
2
1 56
149 0
end_mutex_group
begin_mutex_group
bw
2
1 57
3 0
end_mutex_group
begin_mutex_group
bw
2
1 57
5 0
end_mutex_group
begin_mutex_group
bw
2
1 57
7 0
end_mutex_group
begin_mutex_group
bw
2
1 57
9 0
end_mutex_group
begin_mutex_group
bw
2
1 57
11 0
end_mutex_group
begin_mutex_group
bw
2
1 57
13 0
end_mutex_group
begin_mutex_group
bw
2
1 57
15 0
end_mutex_group
begin_mutex_group
bw
2
1 57
17 0
end_mutex_group
begin_mutex_group
bw
2
1 57
19 0
end_mutex_group
begin_mutex_group
bw
2
1 57
21 0
end_mutex_group
begin_mutex_group
bw
2
1 57
23 0
end_mutex_group
begin_mutex_group
bw
2
1 57
25 0
end_mutex_group
begin_mutex_group
bw
2
1 57
27 0
end_mutex_group
begin_mutex_group
bw
2
1 57
29 0
end_mutex_group
begin_mutex_group
bw
2
1 57
31 0
end_mutex_group
begin_mutex_group
bw
2
1 57
33 0
end_mutex_group
begin_mutex_group
bw
2
1 57
35 0
end_mutex_group
begin_mutex_group
bw
2
1 57
37 0
end_mutex_group
begin_mutex_group
bw
2
1 57
39 0
end_mutex_group
begin_mutex_group
bw
2
1 57
41 0
end_mutex_group
begin_mutex_group
bw
2
1 57
43 0
end_mutex_group
begin_mutex_group
bw
2
1 57
45 0
end_mutex_group
begin_mutex_group
bw
2
1 57
47 0
end_mutex_group
begin_mutex_group
bw
2
1 57
49 0
end_mutex_group
begin_mutex_group
bw
2
1 57
51 0
end_mutex_group
begin_mutex_group
bw
2
1 57
53 0
end_mutex_group
begin_mutex_group
bw
2
1 57
55 0
end_mutex_group
begin_mutex_group
bw
2
1 57
57 0
end_mutex_group
begin_mutex_group
bw
2
1 57
59 0
end_mutex_group
begin_mutex_group
bw
2
1 57
61 0
end_mutex_group
begin_mutex_group
bw
2
1 57
63 0
end_mutex_group
begin_mutex_group
bw
2
1 57
65 0
end_mutex_group
begin_mutex_group
bw
2
1 57
67 0
end_mutex_group
begin_mutex_group
bw
2
1 57
69 0
end_mutex_group
begin_mutex_group
bw
2
1 57
71 0
end_mutex_group
begin_mutex_group
bw
2
1 57
73 0
end_mutex_group
begin_mutex_group
bw
2
1 57
75 0
end_mutex_group
begin_mutex_group
bw
2
1 57
77 0
end_mutex_group
begin_mutex_group
bw
2
1 57
79 0
end_mutex_group
begin_mutex_group
bw
2
1 57
81 0
end_mutex_group
begin_mutex_group
bw
2
1 57
83 0
end_mutex_group
begin_mutex_group
bw
2
1 57
85 0
end_mutex_group
begin_mutex_group
bw
2
1 57
87 0
end_mutex_group
begin_mutex_group
bw
2
1 57
89 0
end_mutex_group
begin_mutex_group
bw
2
1 57
91 0
end_mutex_group
begin_mutex_group
bw
2
1 57
93 0
end_mutex_group
begin_mutex_group
bw
2
1 57
95 0
end_mutex_group
begin_mutex_group
bw
2
1 57
97 0
end_mutex_group
begin_mutex_group
bw
2
1 57
99 0
end_mutex_group
begin_mutex_group
bw
2
1 57
101 0
end_mutex_group
begin_mutex_group
bw
2
1 57
103 0
end_mutex_group
begin_mutex_group
bw
2
1 57
105 0
end_mutex_group
begin_mutex_group
bw
2
1 57
107 0
end_mutex_group
begin_mutex_group
bw
2
1 57
109 0
end_mutex_group
begin_mutex_group
bw
2
1 57
111 0
end_mutex_group
begin_mutex_group
bw
2
1 57
113 0
end_mutex_group
begin_mutex_group
bw
2
1 57
115 0
end_mutex_group
begin_mutex_group
bw
2
1 57
117 0
end_mutex_group
begin_mutex_group
bw
2
1 57
119 0
end_mutex_group
begin_mutex_group
bw
2
1 57
121 0
end_mutex_group
begin_mutex_group
bw
2
1 57
123 0
end_mutex_group
begin_mutex_group
bw
2
1 57
125 0
end_mutex_group
begin_mutex_group
bw
2
1 57
127 0
end_mutex_group
begin_mutex_group
bw
2
1 57
129 0
end_mutex_group
begin_mutex_group
bw
2
1 57
131 0
end_mutex_group
begin_mutex_group
bw
2
1 57
133 0
end_mutex_group
begin_mutex_group
bw
2
1 57
135 0
end_mutex_group
begin_mutex_group
bw
2
1 57
137 0
end_mutex_group
begin_mutex_group
bw
2
1 57
139 0
end_mutex_group
begin_mutex_group
bw
2
1 57
141 0
end_mutex_group
begin_mutex_group
bw
2
1 57
143 0
end_mutex_group
begin_mutex_group
bw
2
1 57
145 0
end_mutex_group
begin_mutex_group
bw
2
1 57
147 0
end_mutex_group
begin_mutex_group
bw
2
1 57
149 0
end_mutex_group
begin_mutex_group
bw
2
1 58
3 0
end_mutex_group
begin_mutex_group
bw
2
1 58
5 0
end_mutex_group
begin_mutex_group
bw
2
1 58
7 0
end_mutex_group
begin_mutex_group
bw
2
1 58
9 0
end_mutex_group
begin_mutex_group
bw
2
1 58
11 0
end_mutex_group
begin_mutex_group
bw
2
1 58
13 0
end_mutex_group
begin_mutex_group
bw
2
1 58
15 0
end_mutex_group
begin_mutex_group
bw
2
1 58
17 0
end_mutex_group
begin_mutex_group
bw
2
1 58
19 0
end_mutex_group
begin_mutex_group
bw
2
1 58
21 0
end_mutex_group
begin_mutex_group
bw
2
1 58
23 0
end_mutex_group
begin_mutex_group
bw
2
1 58
25 0
end_mutex_group
begin_mutex_group
bw
2
1 58
27 0
end_mutex_group
begin_mutex_group
bw
2
1 58
29 0
end_mutex_group
begin_mutex_group
bw
2
1 58
31 0
end_mutex_group
begin_mutex_group
bw
2
1 58
33 0
end_mutex_group
begin_mutex_group
bw
2
1 58
35 0
end_mutex_group
begin_mutex_group
bw
2
1 58
37 0
end_mutex_group
begin_mutex_group
bw
2
1 58
39 0
end_mutex_group
begin_mutex_group
bw
2
1 58
41 0
end_mutex_group
begin_mutex_group
bw
2
1 58
43 0
end_mutex_group
begin_mutex_group
bw
2
1 58
45 0
end_mutex_group
begin_mutex_group
bw
2
1 58
47 0
end_mutex_group
begin_mutex_group
bw
2
1 58
49 0
end_mutex_group
begin_mutex_group
bw
2
1 58
51 0
end_mutex_group
begin_mutex_group
bw
2
1 58
53 0
end_mutex_group
begin_mutex_group
bw
2
1 58
55 0
end_mutex_group
begin_mutex_group
bw
2
1 58
57 0
end_mutex_group
begin_mutex_group
bw
2
1 58
59 0
end_mutex_group
begin_mutex_group
bw
2
1 58
61 0
end_mutex_group
begin_mutex_group
bw
2
1 58
63 0
end_mutex_group
begin_mutex_group
bw
2
1 58
65 0
end_mutex_group
begin_mutex_group
bw
2
1 58
67 0
end_mutex_group
begin_mutex_group
bw
2
1 58
69 0
end_mutex_group
begin_mutex_group
bw
2
1 58
71 0
end_mutex_group
begin_mutex_group
bw
2
1 58
73 0
end_mutex_group
begin_mutex_group
bw
2
1 58
75 0
end_mutex_group
begin_mutex_group
bw
2
1 58
77 0
end_mutex_group
begin_mutex_group
bw
2
1 58
79 0
end_mutex_group
begin_mutex_group
bw
2
1 58
81 0
end_mutex_group
begin_mutex_group
bw
2
1 58
83 0
end_mutex_group
begin_mutex_group
bw
2
1 58
85 0
end_mutex_group
begin_mutex_group
bw
2
1 58
87 0
end_mutex_group
begin_mutex_group
bw
2
1 58
89 0
end_mutex_group
begin_mutex_group
bw
2
1 58
91 0
end_mutex_group
begin_mutex_group
bw
2
1 58
93 0
end_mutex_group
begin_mutex_group
bw
2
1 58
95 0
end_mutex_group
begin_mutex_group
bw
2
1 58
97 0
end_mutex_group
begin_mutex_group
bw
2
1 58
99 0
end_mutex_group
begin_mutex_group
bw
2
1 58
101 0
end_mutex_group
begin_mutex_group
bw
2
1 58
103 0
end_mutex_group
begin_mutex_group
bw
2
1 58
105 0
end_mutex_group
begin_mutex_group
bw
2
1 58
107 0
end_mutex_group
begin_mutex_group
bw
2
1 58
109 0
end_mutex_group
begin_mutex_group
bw
2
1 58
111 0
end_mutex_group
begin_mutex_group
bw
2
1 58
113 0
end_mutex_group
begin_mutex_group
bw
2
1 58
115 0
end_mutex_group
begin_mutex_group
bw
2
1 58
117 0
end_mutex_group
begin_mutex_group
bw
2
1 58
119 0
end_mutex_group
begin_mutex_group
bw
2
1 58
121 0
end_mutex_group
begin_mutex_group
bw
2
1 58
123 0
end_mutex_group
begin_mutex_group
bw
2
1 58
125 0
end_mutex_group
begin_mutex_group
bw
2
1 58
127 0
end_mutex_group
begin_mutex_group
bw
2
1 58
129 0
end_mutex_group
begin_mutex_group
bw
2
1 58
131 0
end_mutex_group
begin_mutex_group
bw
2
1 58
133 0
end_mutex_group
begin_mutex_group
bw
2
1 58
135 0
end_mutex_group
begin_mutex_group
bw
2
1 58
137 0
end_mutex_group
begin_mutex_group
bw
2
1 58
139 0
end_mutex_group
begin_mutex_group
bw
2
1 58
141 0
end_mutex_group
begin_mutex_group
bw
2
1 58
143 0
end_mutex_group
begin_mutex_group
bw
2
1 58
145 0
end_mutex_group
begin_mutex_group
bw
2
1 58
147 0
end_mutex_group
begin_mutex_group
bw
2
1 58
149 0
end_mutex_group
begin_mutex_group
bw
2
1 59
3 0
end_mutex_group
begin_mutex_group
bw
2
1 59
5 0
end_mutex_group
begin_mutex_group
bw
2
1 59
7 0
end_mutex_group
begin_mutex_group
bw
2
1 59
9 0
end_mutex_group
begin_mutex_group
bw
2
1 59
11 0
end_mutex_group
begin_mutex_group
bw
2
1 59
13 0
end_mutex_group
begin_mutex_group
bw
2
1 59
15 0
end_mutex_group
begin_mutex_group
bw
2
1 59
17 0
end_mutex_group
begin_mutex_group
bw
2
1 59
19 0
end_mutex_group
begin_mutex_group
bw
2
1 59
21 0
end_mutex_group
begin_mutex_group
bw
2
1 59
23 0
end_mutex_group
begin_mutex_group
bw
2
1 59
25 0
end_mutex_group
begin_mutex_group
bw
2
1 59
27 0
end_mutex_group
begin_mutex_group
bw
2
1 59
29 0
end_mutex_group
begin_mutex_group
bw
2
1 59
31 0
end_mutex_group
begin_mutex_group
bw
2
1 59
33 0
end_mutex_group
begin_mutex_group
bw
2
1 59
35 0
end_mutex_group
begin_mutex_group
bw
2
1 59
37 0
end_mutex_group
begin_mutex_group
bw
2
1 59
39 0
end_mutex_group
begin_mutex_group
bw
2
1 59
41 0
end_mutex_group
begin_mutex_group
bw
2
1 59
43 0
end_mutex_group
begin_mutex_group
bw
2
1 59
45 0
end_mutex_group
begin_mutex_group
bw
2
1 59
47 0
end_mutex_group
begin_mutex_group
bw
2
1 59
49 0
end_mutex_group
begin_mutex_group
bw
2
1 59
51 0
end_mutex_group
begin_mutex_group
bw
2
1 59
53 0
end_mutex_group
begin_mutex_group
bw
2
1 59
55 0
end_mutex_group
begin_mutex_group
bw
2
1 59
57 0
end_mutex_group
begin_mutex_group
bw
2
1 59
59 0
end_mutex_group
begin_mutex_group
bw
2
1 59
61 0
end_mutex_group
begin_mutex_group
bw
2
1 59
63 0
end_mutex_group
begin_mutex_group
bw
2
1 59
65 0
end_mutex_group
begin_mutex_group
bw
2
1 59
67 0
end_mutex_group
begin_mutex_group
bw
2
1 59
69 0
end_mutex_group
begin_mutex_group
bw
2
1 59
71 0
end_mutex_group
begin_mutex_group
bw
2
1 59
73 0
end_mutex_group
begin_mutex_group
bw
2
1 59
75 0
end_mutex_group
begin_mutex_group
bw
2
1 59
77 0
end_mutex_group
begin_mutex_group
bw
2
1 59
79 0
end_mutex_group
begin_mutex_group
bw
2
1 59
81 0
end_mutex_group
begin_mutex_group
bw
2
1 59
83 0
end_mutex_group
begin_mutex_group
bw
2
1 59
85 0
end_mutex_group
begin_mutex_group
bw
2
1 59
87 0
end_mutex_group
begin_mutex_group
bw
2
1 59
89 0
end_mutex_group
begin_mutex_group
bw
2
1 59
91 0
end_mutex_group
begin_mutex_group
bw
2
1 59
93 0
end_mutex_group
begin_mutex_group
bw
2
1 59
95 0
end_mutex_group
begin_mutex_group
bw
2
1 59
97 0
end_mutex_group
begin_mutex_group
bw
2
1 59
99 0
end_mutex_group
begin_mutex_group
bw
2
1 59
101 0
end_mutex_group
begin_mutex_group
bw
2
1 59
103 0
end_mutex_group
begin_mutex_group
bw
2
1 59
105 0
end_mutex_group
begin_mutex_group
bw
2
1 59
107 0
end_mutex_group
begin_mutex_group
bw
2
1 59
109 0
end_mutex_group
begin_mutex_group
bw
2
1 59
111 0
end_mutex_group
begin_mutex_group
bw
2
1 59
113 0
end_mutex_group
begin_mutex_group
bw
2
1 59
115 0
end_mutex_group
begin_mutex_group
bw
2
1 59
117 0
end_mutex_group
begin_mutex_group
bw
2
1 59
119 0
end_mutex_group
begin_mutex_group
bw
2
1 59
121 0
end_mutex_group
begin_mutex_group
bw
2
1 59
123 0
end_mutex_group
begin_mutex_group
bw
2
1 59
125 0
end_mutex_group
begin_mutex_group
bw
2
1 59
127 0
end_mutex_group
begin_mutex_group
bw
2
1 59
129 0
end_mutex_group
begin_mutex_group
bw
2
1 59
131 0
end_mutex_group
begin_mutex_group
bw
2
1 59
133 0
end_mutex_group
begin_mutex_group
bw
2
1 59
135 0
end_mutex_group
begin_mutex_group
bw
2
1 59
137 0
end_mutex_group
begin_mutex_group
bw
2
1 59
139 0
end_mutex_group
begin_mutex_group
bw
2
1 59
141 0
end_mutex_group
begin_mutex_group
bw
2
1 59
143 0
end_mutex_group
begin_mutex_group
bw
2
1 59
145 0
end_mutex_group
begin_mutex_group
bw
2
1 59
147 0
end_mutex_group
begin_mutex_group
bw
2
1 59
149 0
end_mutex_group
begin_mutex_group
bw
2
1 60
3 0
end_mutex_group
begin_mutex_group
bw
2
1 60
5 0
end_mutex_group
begin_mutex_group
bw
2
1 60
7 0
end_mutex_group
begin_mutex_group
bw
2
1 60
9 0
end_mutex_group
begin_mutex_group
bw
2
1 60
11 0
end_mutex_group
begin_mutex_group
bw
2
1 60
13 0
end_mutex_group
begin_mutex_group
bw
2
1 60
15 0
end_mutex_group
begin_mutex_group
bw
2
1 60
17 0
end_mutex_group
begin_mutex_group
bw
2
1 60
19 0
end_mutex_group
begin_mutex_group
bw
2
1 60
21 0
end_mutex_group
begin_mutex_group
bw
2
1 60
23 0
end_mutex_group
begin_mutex_group
bw
2
1 60
25 0
end_mutex_group
begin_mutex_group
bw
2
1 60
27 0
end_mutex_group
begin_mutex_group
bw
2
1 60
29 0
end_mutex_group
begin_mutex_group
bw
2
1 60
31 0
end_mutex_group
begin_mutex_group
bw
2
1 60
33 0
end_mutex_group
begin_mutex_group
bw
2
1 60
35 0
end_mutex_group
begin_mutex_group
bw
2
1 60
37 0
end_mutex_group
begin_mutex_group
bw
2
1 60
39 0
end_mutex_group
begin_mutex_group
bw
2
1 60
41 0
end_mutex_group
begin_mutex_group
bw
2
1 60
43 0
end_mutex_group
begin_mutex_group
bw
2
1 60
45 0
end_mutex_group
begin_mutex_group
bw
2
1 60
47 0
end_mutex_group
begin_mutex_group
bw
2
1 60
49 0
end_mutex_group
begin_mutex_group
bw
2
1 60
51 0
end_mutex_group
begin_mutex_group
bw
2
1 60
53 0
end_mutex_group
begin_mutex_group
bw
2
1 60
55 0
end_mutex_group
begin_mutex_group
bw
2
1 60
57 0
end_mutex_group
begin_mutex_group
bw
2
1 60
59 0
end_mutex_group
begin_mutex_group
bw
2
1 60
61 0
end_mutex_group
begin_mutex_group
bw
2
1 60
63 0
end_mutex_group
begin_mutex_group
bw
2
1 60
65 0
end_mutex_group
begin_mutex_group
bw
2
1 60
67 0
end_mutex_group
begin_mutex_group
bw
2
1 60
69 0
end_mutex_group
begin_mutex_group
bw
2
1 60
71 0
end_mutex_group
begin_mutex_group
bw
2
1 60
73 0
end_mutex_group
begin_mutex_group
bw
2
1 60
75 0
end_mutex_group
begin_mutex_group
bw
2
1 60
77 0
end_mutex_group
begin_mutex_group
bw
2
1 60
79 0
end_mutex_group
begin_mutex_group
bw
2
1 60
81 0
end_mutex_group
begin_mutex_group
bw
2
1 60
83 0
end_mutex_group
begin_mutex_group
bw
2
1 60
85 0
end_mutex_group
begin_mutex_group
bw
2
1 60
87 0
end_mutex_group
begin_mutex_group
bw
2
1 60
89 0
end_mutex_group
begin_mutex_group
bw
2
1 60
91 0
end_mutex_group
begin_mutex_group
bw
2
1 60
93 0
end_mutex_group
begin_mutex_group
bw
2
1 60
95 0
end_mutex_group
begin_mutex_group
bw
2
1 60
97 0
end_mutex_group
begin_mutex_group
bw
2
1 60
99 0
end_mutex_group
begin_mutex_group
bw
2
1 60
101 0
end_mutex_group
begin_mutex_group
bw
2
1 60
103 0
end_mutex_group
begin_mutex_group
bw
2
1 60
105 0
end_mutex_group
begin_mutex_group
bw
2
1 60
107 0
end_mutex_group
begin_mutex_group
bw
2
1 60
109 0
end_mutex_group
begin_mutex_group
bw
2
1 60
111 0
end_mutex_group
begin_mutex_group
bw
2
1 60
113 0
end_mutex_group
begin_mutex_group
bw
2
1 60
115 0
end_mutex_group
begin_mutex_group
bw
2
1 60
117 0
end_mutex_group
begin_mutex_group
bw
2
1 60
119 0
end_mutex_group
begin_mutex_group
bw
2
1 60
121 0
end_mutex_group
begin_mutex_group
bw
2
1 60
123 0
end_mutex_group
begin_mutex_group
bw
2
1 60
125 0
end_mutex_group
begin_mutex_group
bw
2
1 60
127 0
end_mutex_group
begin_mutex_group
bw
2
1 60
129 0
end_mutex_group
begin_mutex_group
bw
2
1 60
131 0
end_mutex_group
begin_mutex_group
bw
2
1 60
133 0
end_mutex_group
begin_mutex_group
bw
2
1 60
135 0
end_mutex_group
begin_mutex_group
bw
2
1 60
137 0
end_mutex_group
begin_mutex_group
bw
2
1 60
139 0
end_mutex_group
begin_mutex_group
bw
2
1 60
141 0
end_mutex_group
begin_mutex_group
bw
2
1 60
143 0
end_mutex_group
begin_mutex_group
bw
2
1 60
145 0
end_mutex_group
begin_mutex_group
bw
2
1 60
147 0
end_mutex_group
begin_mutex_group
bw
2
1 60
149 0
end_mutex_group
begin_mutex_group
bw
2
1 61
3 0
end_mutex_group
begin_mutex_group
bw
2
1 61
5 0
end_mutex_group
begin_mutex_group
bw
2
1 61
7 0
end_mutex_group
begin_mutex_group
bw
2
1 61
9 0
end_mutex_group
begin_mutex_group
bw
2
1 61
11 0
end_mutex_group
begin_mutex_group
bw
2
1 61
13 0
end_mutex_group
begin_mutex_group
bw
2
1 61
15 0
end_mutex_group
begin_mutex_group
bw
2
1 61
17 0
end_mutex_group
begin_mutex_group
bw
2
1 61
19 0
end_mutex_group
begin_mutex_group
bw
2
1 61
21 0
end_mutex_group
begin_mutex_group
bw
2
1 61
23 0
end_mutex_group
begin_mutex_group
bw
2
1 61
25 0
end_mutex_group
begin_mutex_group
bw
2
1 61
27 0
end_mutex_group
begin_mutex_group
bw
2
1 61
29 0
end_mutex_group
begin_mutex_group
bw
2
1 61
31 0
end_mutex_group
begin_mutex_group
bw
2
1 61
33 0
end_mutex_group
begin_mutex_group
bw
2
1 61
35 0
end_mutex_group
begin_mutex_group
bw
2
1 61
37 0
end_mutex_group
begin_mutex_group
bw
2
1 61
39 0
end_mutex_group
begin_mutex_group
bw
2
1 61
41 0
end_mutex_group
begin_mutex_group
bw
2
1 61
43 0
end_mutex_group
begin_mutex_group
bw
2
1 61
45 0
end_mutex_group
begin_mutex_group
bw
2
1 61
47 0
end_mutex_group
begin_mutex_group
bw
2
1 61
49 0
end_mutex_group
begin_mutex_group
bw
2
1 61
51 0
end_mutex_group
begin_mutex_group
bw
2
1 61
53 0
end_mutex_group
begin_mutex_group
bw
2
1 61
55 0
end_mutex_group
begin_mutex_group
bw
2
1 61
57 0
end_mutex_group
begin_mutex_group
bw
2
1 61
59 0
end_mutex_group
begin_mutex_group
bw
2
1 61
61 0
end_mutex_group
begin_mutex_group
bw
2
1 61
63 0
end_mutex_group
begin_mutex_group
bw
2
1 61
65 0
end_mutex_group
begin_mutex_group
bw
2
1 61
67 0
end_mutex_group
begin_mutex_group
bw
2
1 61
69 0
end_mutex_group
begin_mutex_group
bw
2
1 61
71 0
end_mutex_group
begin_mutex_group
bw
2
1 61
73 0
end_mutex_group
begin_mutex_group
bw
2
1 61
75 0
end_mutex_group
begin_mutex_group
bw
2
1 61
77 0
end_mutex_group
begin_mutex_group
bw
2
1 61
79 0
end_mutex_group
begin_mutex_group
bw
2
1 61
81 0
end_mutex_group
begin_mutex_group
bw
2
1 61
83 0
end_mutex_group
begin_mutex_group
bw
2
1 61
85 0
end_mutex_group
begin_mutex_group
bw
2
1 61
87 0
end_mutex_group
begin_mutex_group
bw
2
1 61
89 0
end_mutex_group
begin_mutex_group
bw
2
1 61
91 0
end_mutex_group
begin_mutex_group
bw
2
1 61
93 0
end_mutex_group
begin_mutex_group
bw
2
1 61
95 0
end_mutex_group
begin_mutex_group
bw
2
1 61
97 0
end_mutex_group
begin_mutex_group
bw
2
1 61
99 0
end_mutex_group
begin_mutex_group
bw
2
1 61
101 0
end_mutex_group
begin_mutex_group
bw
2
1 61
103 0
end_mutex_group
begin_mutex_group
bw
2
1 61
105 0
end_mutex_group
begin_mutex_group
bw
2
1 61
107 0
end_mutex_group
begin_mutex_group
bw
2
1 61
109 0
end_mutex_group
begin_mutex_group
bw
2
1 61
111 0
end_mutex_group
begin_mutex_group
bw
2
1 61
113 0
end_mutex_group
begin_mutex_group
bw
2
1 61
115 0
end_mutex_group
begin_mutex_group
bw
2
1 61
117 0
end_mutex_group
begin_mutex_group
bw
2
1 61
119 0
end_mutex_group
begin_mutex_group
bw
2
1 61
121 0
end_mutex_group
begin_mutex_group
bw
2
1 61
123 0
end_mutex_group
begin_mutex_group
bw
2
1 61
125 0
end_mutex_group
begin_mutex_group
bw
2
1 61
127 0
end_mutex_group
begin_mutex_group
bw
2
1 61
129 0
end_mutex_group
begin_mutex_group
bw
2
1 61
131 0
end_mutex_group
begin_mutex_group
bw
2
1 61
133 0
end_mutex_group
begin_mutex_group
bw
2
1 61
135 0
end_mutex_group
begin_mutex_group
bw
2
1 61
137 0
end_mutex_group
begin_mutex_group
bw
2
1 61
139 0
end_mutex_group
begin_mutex_group
bw
2
1 61
141 0
end_mutex_group
begin_mutex_group
bw
2
1 61
143 0
end_mutex_group
begin_mutex_group
bw
2
1 61
145 0
end_mutex_group
begin_mutex_group
bw
2
1 61
147 0
end_mutex_group
begin_mutex_group
bw
2
1 61
149 0
end_mutex_group
begin_mutex_group
bw
2
1 62
3 0
end_mutex_group
begin_mutex_group
bw
2
1 62
5 0
end_mutex_group
begin_mutex_group
bw
2
1 62
7 0
end_mutex_group
begin_mutex_group
bw
2
1 62
9 0
end_mutex_group
begin_mutex_group
bw
2
1 62
11 0
end_mutex_group
begin_mutex_group
bw
2
1 62
13 0
end_mutex_group
begin_mutex_group
bw
2
1 62
15 0
end_mutex_group
begin_mutex_group
bw
2
1 62
17 0
end_mutex_group
begin_mutex_group
bw
2
1 62
19 0
end_mutex_group
begin_mutex_group
bw
2
1 62
21 0
end_mutex_group
begin_mutex_group
bw
2
1 62
23 0
end_mutex_group
begin_mutex_group
bw
2
1 62
25 0
end_mutex_group
begin_mutex_group
bw
2
1 62
27 0
end_mutex_group
begin_mutex_group
bw
2
1 62
29 0
end_mutex_group
begin_mutex_group
bw
2
1 62
31 0
end_mutex_group
begin_mutex_group
bw
2
1 62
33 0
end_mutex_group
begin_mutex_group
bw
2
1 62
35 0
end_mutex_group
begin_mutex_group
bw
2
1 62
37 0
end_mutex_group
begin_mutex_group
bw
2
1 62
39 0
end_mutex_group
begin_mutex_group
bw
2
1 62
41 0
end_mutex_group
begin_mutex_group
bw
2
1 62
43 0
end_mutex_group
begin_mutex_group
bw
2
1 62
45 0
end_mutex_group
begin_mutex_group
bw
2
1 62
47 0
end_mutex_group
begin_mutex_group
bw
2
1 62
49 0
end_mutex_group
begin_mutex_group
bw
2
1 62
51 0
end_mutex_group
begin_mutex_group
bw
2
1 62
53 0
end_mutex_group
begin_mutex_group
bw
2
1 62
55 0
end_mutex_group
begin_mutex_group
bw
2
1 62
57 0
end_mutex_group
begin_mutex_group
bw
2
1 62
59 0
end_mutex_group
begin_mutex_group
bw
2
1 62
61 0
end_mutex_group
begin_mutex_group
bw
2
1 62
63 0
end_mutex_group
begin_mutex_group
bw
2
1 62
65 0
end_mutex_group
begin_mutex_group
bw
2
1 62
67 0
end_mutex_group
begin_mutex_group
bw
2
1 62
69 0
end_mutex_group
begin_mutex_group
bw
2
1 62
71 0
end_mutex_group
begin_mutex_group
bw
2
1 62
73 0
end_mutex_group
begin_mutex_group
bw
2
1 62
75 0
end_mutex_group
begin_mutex_group
bw
2
1 62
77 0
end_mutex_group
begin_mutex_group
bw
2
1 62
79 0
end_mutex_group
begin_mutex_group
bw
2
1 62
81 0
end_mutex_group
begin_mutex_group
bw
2
1 62
83 0
end_mutex_group
begin_mutex_group
bw
2
1 62
85 0
end_mutex_group
begin_mutex_group
bw
2
1 62
87 0
end_mutex_group
begin_mutex_group
bw
2
1 62
89 0
end_mutex_group
begin_mutex_group
bw
2
1 62
91 0
end_mutex_group
begin_mutex_group
bw
2
1 62
93 0
end_mutex_group
begin_mutex_group
bw
2
1 62
95 0
end_mutex_group
begin_mutex_group
bw
2
1 62
97 0
end_mutex_group
begin_mutex_group
bw
2
1 62
99 0
end_mutex_group
begin_mutex_group
bw
2
1 62
101 0
end_mutex_group
begin_mutex_group
bw
2
1 62
103 0
end_mutex_group
begin_mutex_group
bw
2
1 62
105 0
end_mutex_group
begin_mutex_group
bw
2
1 62
107 0
end_mutex_group
begin_mutex_group
bw
2
1 62
109 0
end_mutex_group
begin_mutex_group
bw
2
1 62
111 0
end_mutex_group
begin_mutex_group
bw
2
1 62
113 0
end_mutex_group
begin_mutex_group
bw
2
1 62
115 0
end_mutex_group
begin_mutex_group
bw
2
1 62
117 0
end_mutex_group
begin_mutex_group
bw
2
1 62
119 0
end_mutex_group
begin_mutex_group
bw
2
1 62
121 0
end_mutex_group
begin_mutex_group
bw
2
1 62
123 0
end_mutex_group
begin_mutex_group
bw
2
1 62
125 0
end_mutex_group
begin_mutex_group
bw
2
1 62
127 0
end_mutex_group
begin_mutex_group
bw
2
1 62
129 0
end_mutex_group
begin_mutex_group
bw
2
1 62
131 0
end_mutex_group
begin_mutex_group
bw
2
1 62
133 0
end_mutex_group
begin_mutex_group
bw
2
1 62
135 0
end_mutex_group
begin_mutex_group
bw
2
1 62
137 0
end_mutex_group
begin_mutex_group
bw
2
1 62
139 0
end_mutex_group
begin_mutex_group
bw
2
1 62
141 0
end_mutex_group
begin_mutex_group
bw
2
1 62
143 0
end_mutex_group
begin_mutex_group
bw
2
1 62
145 0
end_mutex_group
begin_mutex_group
bw
2
1 62
147 0
end_mutex_group
begin_mutex_group
bw
2
1 62
149 0
end_mutex_group
begin_mutex_group
bw
2
1 63
3 0
end_mutex_group
begin_mutex_group
bw
2
1 63
5 0
end_mutex_group
begin_mutex_group
bw
2
1 63
7 0
end_mutex_group
begin_mutex_group
bw
2
1 63
9 0
end_mutex_group
begin_mutex_group
bw
2
1 63
11 0
end_mutex_group
begin_mutex_group
bw
2
1 63
13 0
end_mutex_group
begin_mutex_group
bw
2
1 63
15 0
end_mutex_group
begin_mutex_group
bw
2
1 63
17 0
end_mutex_group
begin_mutex_group
bw
2
1 63
19 0
end_mutex_group
begin_mutex_group
bw
2
1 63
21 0
end_mutex_group
begin_mutex_group
bw
2
1 63
23 0
end_mutex_group
begin_mutex_group
bw
2
1 63
25 0
end_mutex_group
begin_mutex_group
bw
2
1 63
27 0
end_mutex_group
begin_mutex_group
bw
2
1 63
29 0
end_mutex_group
begin_mutex_group
bw
2
1 63
31 0
end_mutex_group
begin_mutex_group
bw
2
1 63
33 0
end_mutex_group
begin_mutex_group
bw
2
1 63
35 0
end_mutex_group
begin_mutex_group
bw
2
1 63
37 0
end_mutex_group
begin_mutex_group
bw
2
1 63
39 0
end_mutex_group
begin_mutex_group
bw
2
1 63
41 0
end_mutex_group
begin_mutex_group
bw
2
1 63
43 0
end_mutex_group
begin_mutex_group
bw
2
1 63
45 0
end_mutex_group
begin_mutex_group
bw
2
1 63
47 0
end_mutex_group
begin_mutex_group
bw
2
1 63
49 0
end_mutex_group
begin_mutex_group
bw
2
1 63
51 0
end_mutex_group
begin_mutex_group
bw
2
1 63
53 0
end_mutex_group
begin_mutex_group
bw
2
1 63
55 0
end_mutex_group
begin_mutex_group
bw
2
1 63
57 0
end_mutex_group
begin_mutex_group
bw
2
1 63
59 0
end_mutex_group
begin_mutex_group
bw
2
1 63
61 0
end_mutex_group
begin_mutex_group
bw
2
1 63
63 0
end_mutex_group
begin_mutex_group
bw
2
1 63
65 0
end_mutex_group
begin_mutex_group
bw
2
1 63
67 0
end_mutex_group
begin_mutex_group
bw
2
1 63
69 0
end_mutex_group
begin_mutex_group
bw
2
1 63
71 0
end_mutex_group
begin_mutex_group
bw
2
1 63
73 0
end_mutex_group
begin_mutex_group
bw
2
1 63
75 0
end_mutex_group
begin_mutex_group
bw
2
1 63
77 0
end_mutex_group
begin_mutex_group
bw
2
1 63
79 0
end_mutex_group
begin_mutex_group
bw
2
1 63
81 0
end_mutex_group
begin_mutex_group
bw
2
1 63
83 0
end_mutex_group
begin_mutex_group
bw
2
1 63
85 0
end_mutex_group
begin_mutex_group
bw
2
1 63
87 0
end_mutex_group
begin_mutex_group
bw
2
1 63
89 0
end_mutex_group
begin_mutex_group
bw
2
1 63
91 0
end_mutex_group
begin_mutex_group
bw
2
1 63
93 0
end_mutex_group
begin_mutex_group
bw
2
1 63
95 0
end_mutex_group
begin_mutex_group
bw
2
1 63
97 0
end_mutex_group
begin_mutex_group
bw
2
1 63
99 0
end_mutex_group
begin_mutex_group
bw
2
1 63
101 0
end_mutex_group
begin_mutex_group
bw
2
1 63
103 0
end_mutex_group
begin_mutex_group
bw
2
1 63
105 0
end_mutex_group
begin_mutex_group
bw
2
1 63
107 0
end_mutex_group
begin_mutex_group
bw
2
1 63
109 0
end_mutex_group
begin_mutex_group
bw
2
1 63
111 0
end_mutex_group
begin_mutex_group
bw
2
1 63
113 0
end_mutex_group
begin_mutex_group
bw
2
1 63
115 0
end_mutex_group
begin_mutex_group
bw
2
1 63
117 0
end_mutex_group
begin_mutex_group
bw
2
1 63
119 0
end_mutex_group
begin_mutex_group
bw
2
1 63
121 0
end_mutex_group
begin_mutex_group
bw
2
1 63
123 0
end_mutex_group
begin_mutex_group
bw
2
1 63
125 0
end_mutex_group
begin_mutex_group
bw
2
1 63
127 0
end_mutex_group
begin_mutex_group
bw
2
1 63
129 0
end_mutex_group
begin_mutex_group
bw
2
1 63
131 0
end_mutex_group
begin_mutex_group
bw
2
1 63
133 0
end_mutex_group
begin_mutex_group
bw
2
1 63
135 0
end_mutex_group
begin_mutex_group
bw
2
1 63
137 0
end_mutex_group
begin_mutex_group
bw
2
1 63
139 0
end_mutex_group
begin_mutex_group
bw
2
1 63
141 0
end_mutex_group
begin_mutex_group
bw
2
1 63
143 0
end_mutex_group
begin_mutex_group
bw
2
1 63
145 0
end_mutex_group
begin_mutex_group
bw
2
1 63
147 0
end_mutex_group
begin_mutex_group
bw
2
1 63
149 0
end_mutex_group
begin_mutex_group
bw
2
1 64
3 0
end_mutex_group
begin_mutex_group
bw
2
1 64
5 0
end_mutex_group
begin_mutex_group
bw
2
1 64
7 0
end_mutex_group
begin_mutex_group
bw
2
1 64
9 0
end_mutex_group
begin_mutex_group
bw
2
1 64
11 0
end_mutex_group
begin_mutex_group
bw
2
1 64
13 0
end_mutex_group
begin_mutex_group
bw
2
1 64
15 0
end_mutex_group
begin_mutex_group
bw
2
1 64
17 0
end_mutex_group
begin_mutex_group
bw
2
1 64
19 0
end_mutex_group
begin_mutex_group
bw
2
1 64
21 0
end_mutex_group
begin_mutex_group
bw
2
1 64
23 0
end_mutex_group
begin_mutex_group
bw
2
1 64
25 0
end_mutex_group
begin_mutex_group
bw
2
1 64
27 0
end_mutex_group
begin_mutex_group
bw
2
1 64
29 0
end_mutex_group
begin_mutex_group
bw
2
1 64
31 0
end_mutex_group
begin_mutex_group
bw
2
1 64
33 0
end_mutex_group
begin_mutex_group
bw
2
1 64
35 0
end_mutex_group
begin_mutex_group
bw
2
1 64
37 0
end_mutex_group
begin_mutex_group
bw
2
1 64
39 0
end_mutex_group
begin_mutex_group
bw
2
1 64
41 0
end_mutex_group
begin_mutex_group
bw
2
1 64
43 0
end_mutex_group
begin_mutex_group
bw
2
1 64
45 0
end_mutex_group
begin_mutex_group
bw
2
1 64
47 0
end_mutex_group
begin_mutex_group
bw
2
1 64
49 0
end_mutex_group
begin_mutex_group
bw
2
1 64
51 0
end_mutex_group
begin_mutex_group
bw
2
1 64
53 0
end_mutex_group
begin_mutex_group
bw
2
1 64
55 0
end_mutex_group
begin_mutex_group
bw
2
1 64
57 0
end_mutex_group
begin_mutex_group
bw
2
1 64
59 0
end_mutex_group
begin_mutex_group
bw
2
1 64
61 0
end_mutex_group
begin_mutex_group
bw
2
1 64
63 0
end_mutex_group
begin_mutex_group
bw
2
1 64
65 0
end_mutex_group
begin_mutex_group
bw
2
1 64
67 0
end_mutex_group
begin_mutex_group
bw
2
1 64
69 0
end_mutex_group
begin_mutex_group
bw
2
1 64
71 0
end_mutex_group
begin_mutex_group
bw
2
1 64
73 0
end_mutex_group
begin_mutex_group
bw
2
1 64
75 0
end_mutex_group
begin_mutex_group
bw
2
1 64
77 0
end_mutex_group
begin_mutex_group
bw
2
1 64
79 0
end_mutex_group
begin_mutex_group
bw
2
1 64
81 0
end_mutex_group
begin_mutex_group
bw
2
1 64
83 0
end_mutex_group
begin_mutex_group
bw
2
1 64
85 0
end_mutex_group
begin_mutex_group
bw
2
1 64
87 0
end_mutex_group
begin_mutex_group
bw
2
1 64
89 0
end_mutex_group
begin_mutex_group
bw
2
1 64
91 0
end_mutex_group
begin_mutex_group
bw
2
1 64
93 0
end_mutex_group
begin_mutex_group
bw
2
1 64
95 0
end_mutex_group
begin_mutex_group
bw
2
1 64
97 0
end_mutex_group
begin_mutex_group
bw
2
1 64
99 0
end_mutex_group
begin_mutex_group
bw
2
1 64
101 0
end_mutex_group
begin_mutex_group
bw
2
1 64
103 0
end_mutex_group
begin_mutex_group
bw
2
1 64
105 0
end_mutex_group
begin_mutex_group
bw
2
1 64
107 0
end_mutex_group
begin_mutex_group
bw
2
1 64
109 0
end_mutex_group
begin_mutex_group
bw
2
1 64
111 0
end_mutex_group
begin_mutex_group
bw
2
1 64
113 0
end_mutex_group
begin_mutex_group
bw
2
1 64
115 0
end_mutex_group
begin_mutex_group
bw
2
1 64
117 0
end_mutex_group
begin_mutex_group
bw
2
1 64
119 0
end_mutex_group
begin_mutex_group
bw
2
1 64
121 0
end_mutex_group
begin_mutex_group
bw
2
1 64
123 0
end_mutex_group
begin_mutex_group
bw
2
1 64
125 0
end_mutex_group
begin_mutex_group
bw
2
1 64
127 0
end_mutex_group
begin_mutex_group
bw
2
1 64
129 0
end_mutex_group
begin_mutex_group
bw
2
1 64
131 0
end_mutex_group
begin_mutex_group
bw
2
1 64
133 0
end_mutex_group
begin_mutex_group
bw
2
1 64
135 0
end_mutex_group
begin_mutex_group
bw
2
1 64
137 0
end_mutex_group
begin_mutex_group
bw
2
1 64
139 0
end_mutex_group
begin_mutex_group
bw
2
1 64
141 0
end_mutex_group
begin_mutex_group
bw
2
1 64
143 0
end_mutex_group
begin_mutex_group
bw
2
1 64
145 0
end_mutex_group
begin_mutex_group
bw
2
1 64
147 0
end_mutex_group
begin_mutex_group
bw
2
1 64
149 0
end_mutex_group
begin_mutex_group
bw
2
1 65
3 0
end_mutex_group
begin_mutex_group
bw
2
1 65
5 0
end_mutex_group
begin_mutex_group
bw
2
1 65
7 0
end_mutex_group
begin_mutex_group
bw
2
1 65
9 0
end_mutex_group
begin_mutex_group
bw
2
1 65
11 0
end_mutex_group
begin_mutex_group
bw
2
1 65
13 0
end_mutex_group
begin_mutex_group
bw
2
1 65
15 0
end_mutex_group
begin_mutex_group
bw
2
1 65
17 0
end_mutex_group
begin_mutex_group
bw
2
1 65
19 0
end_mutex_group
begin_mutex_group
bw
2
1 65
21 0
end_mutex_group
begin_mutex_group
bw
2
1 65
23 0
end_mutex_group
begin_mutex_group
bw
2
1 65
25 0
end_mutex_group
begin_mutex_group
bw
2
1 65
27 0
end_mutex_group
begin_mutex_group
bw
2
1 65
29 0
end_mutex_group
begin_mutex_group
bw
2
1 65
31 0
end_mutex_group
begin_mutex_group
bw
2
1 65
33 0
end_mutex_group
begin_mutex_group
bw
2
1 65
35 0
end_mutex_group
begin_mutex_group
bw
2
1 65
37 0
end_mutex_group
begin_mutex_group
bw
2
1 65
39 0
end_mutex_group
begin_mutex_group
bw
2
1 65
41 0
end_mutex_group
begin_mutex_group
bw
2
1 65
43 0
end_mutex_group
begin_mutex_group
bw
2
1 65
45 0
end_mutex_group
begin_mutex_group
bw
2
1 65
47 0
end_mutex_group
begin_mutex_group
bw
2
1 65
49 0
end_mutex_group
begin_mutex_group
bw
2
1 65
51 0
end_mutex_group
begin_mutex_group
bw
2
1 65
53 0
end_mutex_group
begin_mutex_group
bw
2
1 65
55 0
end_mutex_group
begin_mutex_group
bw
2
1 65
57 0
end_mutex_group
begin_mutex_group
bw
2
1 65
59 0
end_mutex_group
begin_mutex_group
bw
2
1 65
61 0
end_mutex_group
begin_mutex_group
bw
2
1 65
63 0
end_mutex_group
begin_mutex_group
bw
2
1 65
65 0
end_mutex_group
begin_mutex_group
bw
2
1 65
67 0
end_mutex_group
begin_mutex_group
bw
2
1 65
69 0
end_mutex_group
begin_mutex_group
bw
2
1 65
71 0
end_mutex_group
begin_mutex_group
bw
2
1 65
73 0
end_mutex_group
begin_mutex_group
bw
2
1 65
75 0
end_mutex_group
begin_mutex_group
bw
2
1 65
77 0
end_mutex_group
begin_mutex_group
bw
2
1 65
79 0
end_mutex_group
begin_mutex_group
bw
2
1 65
81 0
end_mutex_group
begin_mutex_group
bw
2
1 65
83 0
end_mutex_group
begin_mutex_group
bw
2
1 65
85 0
end_mutex_group
begin_mutex_group
bw
2
1 65
87 0
end_mutex_group
begin_mutex_group
bw
2
1 65
89 0
end_mutex_group
begin_mutex_group
bw
2
1 65
91 0
end_mutex_group
begin_mutex_group
bw
2
1 65
93 0
end_mutex_group
begin_mutex_group
bw
2
1 65
95 0
end_mutex_group
begin_mutex_group
bw
2
1 65
97 0
end_mutex_group
begin_mutex_group
bw
2
1 65
99 0
end_mutex_group
begin_mutex_group
bw
2
1 65
101 0
end_mutex_group
begin_mutex_group
bw
2
1 65
103 0
end_mutex_group
begin_mutex_group
bw
2
1 65
105 0
end_mutex_group
begin_mutex_group
bw
2
1 65
107 0
end_mutex_group
begin_mutex_group
bw
2
1 65
109 0
end_mutex_group
begin_mutex_group
bw
2
1 65
111 0
end_mutex_group
begin_mutex_group
bw
2
1 65
113 0
end_mutex_group
begin_mutex_group
bw
2
1 65
115 0
end_mutex_group
begin_mutex_group
bw
2
1 65
117 0
end_mutex_group
begin_mutex_group
bw
2
1 65
119 0
end_mutex_group
begin_mutex_group
bw
2
1 65
121 0
end_mutex_group
begin_mutex_group
bw
2
1 65
123 0
end_mutex_group
begin_mutex_group
bw
2
1 65
125 0
end_mutex_group
begin_mutex_group
bw
2
1 65
127 0
end_mutex_group
begin_mutex_group
bw
2
1 65
129 0
end_mutex_group
begin_mutex_group
bw
2
1 65
131 0
end_mutex_group
begin_mutex_group
bw
2
1 65
133 0
end_mutex_group
begin_mutex_group
bw
2
1 65
135 0
end_mutex_group
begin_mutex_group
bw
2
1 65
137 0
end_mutex_group
begin_mutex_group
bw
2
1 65
139 0
end_mutex_group
begin_mutex_group
bw
2
1 65
141 0
end_mutex_group
begin_mutex_group
bw
2
1 65
143 0
end_mutex_group
begin_mutex_group
bw
2
1 65
145 0
end_mutex_group
begin_mutex_group
bw
2
1 65
147 0
end_mutex_group
begin_mutex_group
bw
2
1 65
149 0
end_mutex_group
begin_mutex_group
bw
2
1 66
3 0
end_mutex_group
begin_mutex_group
bw
2
1 66
5 0
end_mutex_group
begin_mutex_group
bw
2
1 66
7 0
end_mutex_group
begin_mutex_group
bw
2
1 66
9 0
end_mutex_group
begin_mutex_group
bw
2
1 66
11 0
end_mutex_group
begin_mutex_group
bw
2
1 66
13 0
end_mutex_group
begin_mutex_group
bw
2
1 66
15 0
end_mutex_group
begin_mutex_group
bw
2
1 66
17 0
end_mutex_group
begin_mutex_group
bw
2
1 66
19 0
end_mutex_group
begin_mutex_group
bw
2
1 66
21 0
end_mutex_group
begin_mutex_group
bw
2
1 66
23 0
end_mutex_group
begin_mutex_group
bw
2
1 66
25 0
end_mutex_group
begin_mutex_group
bw
2
1 66
27 0
end_mutex_group
begin_mutex_group
bw
2
1 66
29 0
end_mutex_group
begin_mutex_group
bw
2
1 66
31 0
end_mutex_group
begin_mutex_group
bw
2
1 66
33 0
end_mutex_group
begin_mutex_group
bw
2
1 66
35 0
end_mutex_group
begin_mutex_group
bw
2
1 66
37 0
end_mutex_group
begin_mutex_group
bw
2
1 66
39 0
end_mutex_group
begin_mutex_group
bw
2
1 66
41 0
end_mutex_group
begin_mutex_group
bw
2
1 66
43 0
end_mutex_group
begin_mutex_group
bw
2
1 66
45 0
end_mutex_group
begin_mutex_group
bw
2
1 66
47 0
end_mutex_group
begin_mutex_group
bw
2
1 66
49 0
end_mutex_group
begin_mutex_group
bw
2
1 66
51 0
end_mutex_group
begin_mutex_group
bw
2
1 66
53 0
end_mutex_group
begin_mutex_group
bw
2
1 66
55 0
end_mutex_group
begin_mutex_group
bw
2
1 66
57 0
end_mutex_group
begin_mutex_group
bw
2
1 66
59 0
end_mutex_group
begin_mutex_group
bw
2
1 66
61 0
end_mutex_group
begin_mutex_group
bw
2
1 66
63 0
end_mutex_group
begin_mutex_group
bw
2
1 66
65 0
end_mutex_group
begin_mutex_group
bw
2
1 66
67 0
end_mutex_group
begin_mutex_group
bw
2
1 66
69 0
end_mutex_group
begin_mutex_group
bw
2
1 66
71 0
end_mutex_group
begin_mutex_group
bw
2
1 66
73 0
end_mutex_group
begin_mutex_group
bw
2
1 66
75 0
end_mutex_group
begin_mutex_group
bw
2
1 66
77 0
end_mutex_group
begin_mutex_group
bw
2
1 66
79 0
end_mutex_group
begin_mutex_group
bw
2
1 66
81 0
end_mutex_group
begin_mutex_group
bw
2
1 66
83 0
end_mutex_group
begin_mutex_group
bw
2
1 66
85 0
end_mutex_group
begin_mutex_group
bw
2
1 66
87 0
end_mutex_group
begin_mutex_group
bw
2
1 66
89 0
end_mutex_group
begin_mutex_group
bw
2
1 66
91 0
end_mutex_group
begin_mutex_group
bw
2
1 66
93 0
end_mutex_group
begin_mutex_group
bw
2
1 66
95 0
end_mutex_group
begin_mutex_group
bw
2
1 66
97 0
end_mutex_group
begin_mutex_group
bw
2
1 66
99 0
end_mutex_group
begin_mutex_group
bw
2
1 66
101 0
end_mutex_group
begin_mutex_group
bw
2
1 66
103 0
end_mutex_group
begin_mutex_group
bw
2
1 66
105 0
end_mutex_group
begin_mutex_group
bw
2
1 66
107 0
end_mutex_group
begin_mutex_group
bw
2
1 66
109 0
end_mutex_group
begin_mutex_group
bw
2
1 66
111 0
end_mutex_group
begin_mutex_group
bw
2
1 66
113 0
end_mutex_group
begin_mutex_group
bw
2
1 66
115 0
end_mutex_group
begin_mutex_group
bw
2
1 66
117 0
end_mutex_group
begin_mutex_group
bw
2
1 66
119 0
end_mutex_group
begin_mutex_group
bw
2
1 66
121 0
end_mutex_group
begin_mutex_group
bw
2
1 66
123 0
end_mutex_group
begin_mutex_group
bw
2
1 66
125 0
end_mutex_group
begin_mutex_group
bw
2
1 66
127 0
end_mutex_group
begin_mutex_group
bw
2
1 66
129 0
end_mutex_group
begin_mutex_group
bw
2
1 66
131 0
end_mutex_group
begin_mutex_group
bw
2
1 66
133 0
end_mutex_group
begin_mutex_group
bw
2
1 66
135 0
end_mutex_group
begin_mutex_group
bw
2
1 66
137 0
end_mutex_group
begin_mutex_group
bw
2
1 66
139 0
end_mutex_group
begin_mutex_group
bw
2
1 66
141 0
end_mutex_group
begin_mutex_group
bw
2
1 66
143 0
end_mutex_group
begin_mutex_group
bw
2
1 66
145 0
end_mutex_group
begin_mutex_group
bw
2
1 66
147 0
end_mutex_group
begin_mutex_group
bw
2
1 66
149 0
end_mutex_group
begin_mutex_group
bw
2
1 67
3 0
end_mutex_group
begin_mutex_group
bw
2
1 67
5 0
end_mutex_group
begin_mutex_group
bw
2
1 67
7 0
end_mutex_group
begin_mutex_group
bw
2
1 67
9 0
end_mutex_group
begin_mutex_group
bw
2
1 67
11 0
end_mutex_group
begin_mutex_group
bw
2
1 67
13 0
end_mutex_group
begin_mutex_group
bw
2
1 67
15 0
end_mutex_group
begin_mutex_group
bw
2
1 67
17 0
end_mutex_group
begin_mutex_group
bw
2
1 67
19 0
end_mutex_group
begin_mutex_group
bw
2
1 67
21 0
end_mutex_group
begin_mutex_group
bw
2
1 67
23 0
end_mutex_group
begin_mutex_group
bw
2
1 67
25 0
end_mutex_group
begin_mutex_group
bw
2
1 67
27 0
end_mutex_group
begin_mutex_group
bw
2
1 67
29 0
end_mutex_group
begin_mutex_group
bw
2
1 67
31 0
end_mutex_group
begin_mutex_group
bw
2
1 67
33 0
end_mutex_group
begin_mutex_group
bw
2
1 67
35 0
end_mutex_group
begin_mutex_group
bw
2
1 67
37 0
end_mutex_group
begin_mutex_group
bw
2
1 67
39 0
end_mutex_group
begin_mutex_group
bw
2
1 67
41 0
end_mutex_group
begin_mutex_group
bw
2
1 67
43 0
end_mutex_group
begin_mutex_group
bw
2
1 67
45 0
end_mutex_group
begin_mutex_group
bw
2
1 67
47 0
end_mutex_group
begin_mutex_group
bw
2
1 67
49 0
end_mutex_group
begin_mutex_group
bw
2
1 67
51 0
end_mutex_group
begin_mutex_group
bw
2
1 67
53 0
end_mutex_group
begin_mutex_group
bw
2
1 67
55 0
end_mutex_group
begin_mutex_group
bw
2
1 67
57 0
end_mutex_group
begin_mutex_group
bw
2
1 67
59 0
end_mutex_group
begin_mutex_group
bw
2
1 67
61 0
end_mutex_group
begin_mutex_group
bw
2
1 67
63 0
end_mutex_group
begin_mutex_group
bw
2
1 67
65 0
end_mutex_group
begin_mutex_group
bw
2
1 67
67 0
end_mutex_group
begin_mutex_group
bw
2
1 67
69 0
end_mutex_group
begin_mutex_group
bw
2
1 67
71 0
end_mutex_group
begin_mutex_group
bw
2
1 67
73 0
end_mutex_group
begin_mutex_group
bw
2
1 67
75 0
end_mutex_group
begin_mutex_group
bw
2
1 67
77 0
end_mutex_group
begin_mutex_group
bw
2
1 67
79 0
end_mutex_group
begin_mutex_group
bw
2
1 67
81 0
end_mutex_group
begin_mutex_group
bw
2
1 67
83 0
end_mutex_group
begin_mutex_group
bw
2
1 67
85 0
end_mutex_group
begin_mutex_group
bw
2
1 67
87 0
end_mutex_group
begin_mutex_group
bw
2
1 67
89 0
end_mutex_group
begin_mutex_group
bw
2
1 67
91 0
end_mutex_group
begin_mutex_group
bw
2
1 67
93 0
end_mutex_group
begin_mutex_group
bw
2
1 67
95 0
end_mutex_group
begin_mutex_group
bw
2
1 67
97 0
end_mutex_group
begin_mutex_group
bw
2
1 67
99 0
end_mutex_group
begin_mutex_group
bw
2
1 67
101 0
end_mutex_group
begin_mutex_group
bw
2
1 67
103 0
end_mutex_group
begin_mutex_group
bw
2
1 67
105 0
end_mutex_group
begin_mutex_group
bw
2
1 67
107 0
end_mutex_group
begin_mutex_group
bw
2
1 67
109 0
end_mutex_group
begin_mutex_group
bw
2
1 67
111 0
end_mutex_group
begin_mutex_group
bw
2
1 67
113 0
end_mutex_group
begin_mutex_group
bw
2
1 67
115 0
end_mutex_group
begin_mutex_group
bw
2
1 67
117 0
end_mutex_group
begin_mutex_group
bw
2
1 67
119 0
end_mutex_group
begin_mutex_group
bw
2
1 67
121 0
end_mutex_group
begin_mutex_group
bw
2
1 67
123 0
end_mutex_group
begin_mutex_group
bw
2
1 67
125 0
end_mutex_group
begin_mutex_group
bw
2
1 67
127 0
end_mutex_group
begin_mutex_group
bw
2
1 67
129 0
end_mutex_group
begin_mutex_group
bw
2
1 67
131 0
end_mutex_group
begin_mutex_group
bw
2
1 67
133 0
end_mutex_group
begin_mutex_group
bw
2
1 67
135 0
end_mutex_group
begin_mutex_group
bw
2
1 67
137 0
end_mutex_group
begin_mutex_group
bw
2
1 67
139 0
end_mutex_group
begin_mutex_group
bw
2
1 67
141 0
end_mutex_group
begin_mutex_group
bw
2
1 67
143 0
end_mutex_group
begin_mutex_group
bw
2
1 67
145 0
end_mutex_group
begin_mutex_group
bw
2
1 67
147 0
end_mutex_group
begin_mutex_group
bw
2
1 67
149 0
end_mutex_group
begin_mutex_group
bw
2
1 68
3 0
end_mutex_group
begin_mutex_group
bw
2
1 68
5 0
end_mutex_group
begin_mutex_group
bw
2
1 68
7 0
end_mutex_group
begin_mutex_group
bw
2
1 68
9 0
end_mutex_group
begin_mutex_group
bw
2
1 68
11 0
end_mutex_group
begin_mutex_group
bw
2
1 68
13 0
end_mutex_group
begin_mutex_group
bw
2
1 68
15 0
end_mutex_group
begin_mutex_group
bw
2
1 68
17 0
end_mutex_group
begin_mutex_group
bw
2
1 68
19 0
end_mutex_group
begin_mutex_group
bw
2
1 68
21 0
end_mutex_group
begin_mutex_group
bw
2
1 68
23 0
end_mutex_group
begin_mutex_group
bw
2
1 68
25 0
end_mutex_group
begin_mutex_group
bw
2
1 68
27 0
end_mutex_group
begin_mutex_group
bw
2
1 68
29 0
end_mutex_group
begin_mutex_group
bw
2
1 68
31 0
end_mutex_group
begin_mutex_group
bw
2
1 68
33 0
end_mutex_group
begin_mutex_group
bw
2
1 68
35 0
end_mutex_group
begin_mutex_group
bw
2
1 68
37 0
end_mutex_group
begin_mutex_group
bw
2
1 68
39 0
end_mutex_group
begin_mutex_group
bw
2
1 68
41 0
end_mutex_group
begin_mutex_group
bw
2
1 68
43 0
end_mutex_group
begin_mutex_group
bw
2
1 68
45 0
end_mutex_group
begin_mutex_group
bw
2
1 68
47 0
end_mutex_group
begin_mutex_group
bw
2
1 68
49 0
end_mutex_group
begin_mutex_group
bw
2
1 68
51 0
end_mutex_group
begin_mutex_group
bw
2
1 68
53 0
end_mutex_group
begin_mutex_group
bw
2
1 68
55 0
end_mutex_group
begin_mutex_group
bw
2
1 68
57 0
end_mutex_group
begin_mutex_group
bw
2
1 68
59 0
end_mutex_group
begin_mutex_group
bw
2
1 68
61 0
end_mutex_group
begin_mutex_group
bw
2
1 68
63 0
end_mutex_group
begin_mutex_group
bw
2
1 68
65 0
end_mutex_group
begin_mutex_group
bw
2
1 68
67 0
end_mutex_group
begin_mutex_group
bw
2
1 68
69 0
end_mutex_group
begin_mutex_group
bw
2
1 68
71 0
end_mutex_group
begin_mutex_group
bw
2
1 68
73 0
end_mutex_group
begin_mutex_group
bw
2
1 68
75 0
end_mutex_group
begin_mutex_group
bw
2
1 68
77 0
end_mutex_group
begin_mutex_group
bw
2
1 68
79 0
end_mutex_group
begin_mutex_group
bw
2
1 68
81 0
end_mutex_group
begin_mutex_group
bw
2
1 68
83 0
end_mutex_group
begin_mutex_group
bw
2
1 68
85 0
end_mutex_group
begin_mutex_group
bw
2
1 68
87 0
end_mutex_group
begin_mutex_group
bw
2
1 68
89 0
end_mutex_group
begin_mutex_group
bw
2
1 68
91 0
end_mutex_group
begin_mutex_group
bw
2
1 68
93 0
end_mutex_group
begin_mutex_group
bw
2
1 68
95 0
end_mutex_group
begin_mutex_group
bw
2
1 68
97 0
end_mutex_group
begin_mutex_group
bw
2
1 68
99 0
end_mutex_group
begin_mutex_group
bw
2
1 68
101 0
end_mutex_group
begin_mutex_group
bw
2
1 68
103 0
end_mutex_group
begin_mutex_group
bw
2
1 68
105 0
end_mutex_group
begin_mutex_group
bw
2
1 68
107 0
end_mutex_group
begin_mutex_group
bw
2
1 68
109 0
end_mutex_group
begin_mutex_group
bw
2
1 68
111 0
end_mutex_group
begin_mutex_group
bw
2
1 68
113 0
end_mutex_group
begin_mutex_group
bw
2
1 68
115 0
end_mutex_group
begin_mutex_group
bw
2
1 68
117 0
end_mutex_group
begin_mutex_group
bw
2
1 68
119 0
end_mutex_group
begin_mutex_group
bw
2
1 68
121 0
end_mutex_group
begin_mutex_group
bw
2
1 68
123 0
end_mutex_group
begin_mutex_group
bw
2
1 68
125 0
end_mutex_group
begin_mutex_group
bw
2
1 68
127 0
end_mutex_group
begin_mutex_group
bw
2
1 68
129 0
end_mutex_group
begin_mutex_group
bw
2
1 68
131 0
end_mutex_group
begin_mutex_group
bw
2
1 68
133 0
end_mutex_group
begin_mutex_group
bw
2
1 68
135 0
end_mutex_group
begin_mutex_group
bw
2
1 68
137 0
end_mutex_group
begin_mutex_group
bw
2
1 68
139 0
end_mutex_group
begin_mutex_group
bw
2
1 68
141 0
end_mutex_group
begin_mutex_group
bw
2
1 68
143 0
end_mutex_group
begin_mutex_group
bw
2
1 68
145 0
end_mutex_group
begin_mutex_group
bw
2
1 68
147 0
end_mutex_group
begin_mutex_group
bw
2
1 68
149 0
end_mutex_group
begin_mutex_group
bw
2
1 69
3 0
end_mutex_group
begin_mutex_group
bw
2
1 69
5 0
end_mutex_group
begin_mutex_group
bw
2
1 69
7 0
end_mutex_group
begin_mutex_group
bw
2
1 69
9 0
end_mutex_group
begin_mutex_group
bw
2
1 69
11 0
end_mutex_group
begin_mutex_group
bw
2
1 69
13 0
end_mutex_group
begin_mutex_group
bw
2
1 69
15 0
end_mutex_group
begin_mutex_group
bw
2
1 69
17 0
end_mutex_group
begin_mutex_group
bw
2
1 69
19 0
end_mutex_group
begin_mutex_group
bw
2
1 69
21 0
end_mutex_group
begin_mutex_group
bw
2
1 69
23 0
end_mutex_group
begin_mutex_group
bw
2
1 69
25 0
end_mutex_group
begin_mutex_group
bw
2
1 69
27 0
end_mutex_group
begin_mutex_group
bw
2
1 69
29 0
end_mutex_group
begin_mutex_group
bw
2
1 69
31 0
end_mutex_group
begin_mutex_group
bw
2
1 69
33 0
end_mutex_group
begin_mutex_group
bw
2
1 69
35 0
end_mutex_group
begin_mutex_group
bw
2
1 69
37 0
end_mutex_group
begin_mutex_group
bw
2
1 69
39 0
end_mutex_group
begin_mutex_group
bw
2
1 69
41 0
end_mutex_group
begin_mutex_group
bw
2
1 69
43 0
end_mutex_group
begin_mutex_group
bw
2
1 69
45 0
end_mutex_group
begin_mutex_group
bw
2
1 69
47 0
end_mutex_group
begin_mutex_group
bw
2
1 69
49 0
end_mutex_group
begin_mutex_group
bw
2
1 69
51 0
end_mutex_group
begin_mutex_group
bw
2
1 69
53 0
end_mutex_group
begin_mutex_group
bw
2
1 69
55 0
end_mutex_group
begin_mutex_group
bw
2
1 69
57 0
end_mutex_group
begin_mutex_group
bw
2
1 69
59 0
end_mutex_group
begin_mutex_group
bw
2
1 69
61 0
end_mutex_group
begin_mutex_group
bw
2
1 69
63 0
end_mutex_group
begin_mutex_group
bw
2
1 69
65 0
end_mutex_group
begin_mutex_group
bw
2
1 69
67 0
end_mutex_group
begin_mutex_group
bw
2
1 69
69 0
end_mutex_group
begin_mutex_group
bw
2
1 69
71 0
end_mutex_group
begin_mutex_group
bw
2
1 69
73 0
end_mutex_group
begin_mutex_group
bw
2
1 69
75 0
end_mutex_group
begin_mutex_group
bw
2
1 69
77 0
end_mutex_group
begin_mutex_group
bw
2
1 69
79 0
end_mutex_group
begin_mutex_group
bw
2
1 69
81 0
end_mutex_group
begin_mutex_group
bw
2
1 69
83 0
end_mutex_group
begin_mutex_group
bw
2
1 69
85 0
end_mutex_group
begin_mutex_group
bw
2
1 69
87 0
end_mutex_group
begin_mutex_group
bw
2
1 69
89 0
end_mutex_group
begin_mutex_group
bw
2
1 69
91 0
end_mutex_group
begin_mutex_group
bw
2
1 69
93 0
end_mutex_group
begin_mutex_group
bw
2
1 69
95 0
end_mutex_group
begin_mutex_group
bw
2
1 69
97 0
end_mutex_group
begin_mutex_group
bw
2
1 69
99 0
end_mutex_group
begin_mutex_group
bw
2
1 69
101 0
end_mutex_group
begin_mutex_group
bw
2
1 69
103 0
end_mutex_group
begin_mutex_group
bw
2
1 69
105 0
end_mutex_group
begin_mutex_group
bw
2
1 69
107 0
end_mutex_group
begin_mutex_group
bw
2
1 69
109 0
end_mutex_group
begin_mutex_group
bw
2
1 69
111 0
end_mutex_group
begin_mutex_group
bw
2
1 69
113 0
end_mutex_group
begin_mutex_group
bw
2
1 69
115 0
end_mutex_group
begin_mutex_group
bw
2
1 69
117 0
end_mutex_group
begin_mutex_group
bw
2
1 69
119 0
end_mutex_group
begin_mutex_group
bw
2
1 69
121 0
end_mutex_group
begin_mutex_group
bw
2
1 69
123 0
end_mutex_group
begin_mutex_group
bw
2
1 69
125 0
end_mutex_group
begin_mutex_group
bw
2
1 69
127 0
end_mutex_group
begin_mutex_group
bw
2
1 69
129 0
end_mutex_group
begin_mutex_group
bw
2
1 69
131 0
end_mutex_group
begin_mutex_group
bw
2
1 69
133 0
end_mutex_group
begin_mutex_group
bw
2
1 69
135 0
end_mutex_group
begin_mutex_group
bw
2
1 69
137 0
end_mutex_group
begin_mutex_group
bw
2
1 69
139 0
end_mutex_group
begin_mutex_group
bw
2
1 69
141 0
end_mutex_group
begin_mutex_group
bw
2
1 69
143 0
end_mutex_group
begin_mutex_group
bw
2
1 69
145 0
end_mutex_group
begin_mutex_group
bw
2
1 69
147 0
end_mutex_group
begin_mutex_group
bw
2
1 69
149 0
end_mutex_group
begin_mutex_group
bw
2
1 70
3 0
end_mutex_group
begin_mutex_group
bw
2
1 70
5 0
end_mutex_group
begin_mutex_group
bw
2
1 70
7 0
end_mutex_group
begin_mutex_group
bw
2
1 70
9 0
end_mutex_group
begin_mutex_group
bw
2
1 70
11 0
end_mutex_group
begin_mutex_group
bw
2
1 70
13 0
end_mutex_group
begin_mutex_group
bw
2
1 70
15 0
end_mutex_group
begin_mutex_group
bw
2
1 70
17 0
end_mutex_group
begin_mutex_group
bw
2
1 70
19 0
end_mutex_group
begin_mutex_group
bw
2
1 70
21 0
end_mutex_group
begin_mutex_group
bw
2
1 70
23 0
end_mutex_group
begin_mutex_group
bw
2
1 70
25 0
end_mutex_group
begin_mutex_group
bw
2
1 70
27 0
end_mutex_group
begin_mutex_group
bw
2
1 70
29 0
end_mutex_group
begin_mutex_group
bw
2
1 70
31 0
end_mutex_group
begin_mutex_group
bw
2
1 70
33 0
end_mutex_group
begin_mutex_group
bw
2
1 70
35 0
end_mutex_group
begin_mutex_group
bw
2
1 70
37 0
end_mutex_group
begin_mutex_group
bw
2
1 70
39 0
end_mutex_group
begin_mutex_group
bw
2
1 70
41 0
end_mutex_group
begin_mutex_group
bw
2
1 70
43 0
end_mutex_group
begin_mutex_group
bw
2
1 70
45 0
end_mutex_group
begin_mutex_group
bw
2
1 70
47 0
end_mutex_group
begin_mutex_group
bw
2
1 70
49 0
end_mutex_group
begin_mutex_group
bw
2
1 70
51 0
end_mutex_group
begin_mutex_group
bw
2
1 70
53 0
end_mutex_group
begin_mutex_group
bw
2
1 70
55 0
end_mutex_group
begin_mutex_group
bw
2
1 70
57 0
end_mutex_group
begin_mutex_group
bw
2
1 70
59 0
end_mutex_group
begin_mutex_group
bw
2
1 70
61 0
end_mutex_group
begin_mutex_group
bw
2
1 70
63 0
end_mutex_group
begin_mutex_group
bw
2
1 70
65 0
end_mutex_group
begin_mutex_group
bw
2
1 70
67 0
end_mutex_group
begin_mutex_group
bw
2
1 70
69 0
end_mutex_group
begin_mutex_group
bw
2
1 70
71 0
end_mutex_group
begin_mutex_group
bw
2
1 70
73 0
end_mutex_group
begin_mutex_group
bw
2
1 70
75 0
end_mutex_group
begin_mutex_group
bw
2
1 70
77 0
end_mutex_group
begin_mutex_group
bw
2
1 70
79 0
end_mutex_group
begin_mutex_group
bw
2
1 70
81 0
end_mutex_group
begin_mutex_group
bw
2
1 70
83 0
end_mutex_group
begin_mutex_group
bw
2
1 70
85 0
end_mutex_group
begin_mutex_group
bw
2
1 70
87 0
end_mutex_group
begin_mutex_group
bw
2
1 70
89 0
end_mutex_group
begin_mutex_group
bw
2
1 70
91 0
end_mutex_group
begin_mutex_group
bw
2
1 70
93 0
end_mutex_group
begin_mutex_group
bw
2
1 70
95 0
end_mutex_group
begin_mutex_group
bw
2
1 70
97 0
end_mutex_group
begin_mutex_group
bw
2
1 70
99 0
end_mutex_group
begin_mutex_group
bw
2
1 70
101 0
end_mutex_group
begin_mutex_group
bw
2
1 70
103 0
end_mutex_group
begin_mutex_group
bw
2
1 70
105 0
end_mutex_group
begin_mutex_group
bw
2
1 70
107 0
end_mutex_group
begin_mutex_group
bw
2
1 70
109 0
end_mutex_group
begin_mutex_group
bw
2
1 70
111 0
end_mutex_group
begin_mutex_group
bw
2
1 70
113 0
end_mutex_group
begin_mutex_group
bw
2
1 70
115 0
end_mutex_group
begin_mutex_group
bw
2
1 70
117 0
end_mutex_group
begin_mutex_group
bw
2
1 70
119 0
end_mutex_group
begin_mutex_group
bw
2
1 70
121 0
end_mutex_group
begin_mutex_group
bw
2
1 70
123 0
end_mutex_group
begin_mutex_group
bw
2
1 70
125 0
end_mutex_group
begin_mutex_group
bw
2
1 70
127 0
end_mutex_group
begin_mutex_group
bw
2
1 70
129 0
end_mutex_group
begin_mutex_group
bw
2
1 70
131 0
end_mutex_group
begin_mutex_group
bw
2
1 70
133 0
end_mutex_group
begin_mutex_group
bw
2
1 70
135 0
end_mutex_group
begin_mutex_group
bw
2
1 70
137 0
end_mutex_group
begin_mutex_group
bw
2
1 70
139 0
end_mutex_group
begin_mutex_group
bw
2
1 70
141 0
end_mutex_group
begin_mutex_group
bw
2
1 70
143 0
end_mutex_group
begin_mutex_group
bw
2
1 70
145 0
end_mutex_group
begin_mutex_group
bw
2
1 70
147 0
end_mutex_group
begin_mutex_group
bw
2
1 70
149 0
end_mutex_group
begin_mutex_group
bw
2
1 71
3 0
end_mutex_group
begin_mutex_group
bw
2
1 71
5 0
end_mutex_group
begin_mutex_group
bw
2
1 71
7 0
end_mutex_group
begin_mutex_group
bw
2
1 71
9 0
end_mutex_group
begin_mutex_group
bw
2
1 71
11 0
end_mutex_group
begin_mutex_group
bw
2
1 71
13 0
end_mutex_group
begin_mutex_group
bw
2
1 71
15 0
end_mutex_group
begin_mutex_group
bw
2
1 71
17 0
end_mutex_group
begin_mutex_group
bw
2
1 71
19 0
end_mutex_group
begin_mutex_group
bw
2
1 71
21 0
end_mutex_group
begin_mutex_group
bw
2
1 71
23 0
end_mutex_group
begin_mutex_group
bw
2
1 71
25 0
end_mutex_group
begin_mutex_group
bw
2
1 71
27 0
end_mutex_group
begin_mutex_group
bw
2
1 71
29 0
end_mutex_group
begin_mutex_group
bw
2
1 71
31 0
end_mutex_group
begin_mutex_group
bw
2
1 71
33 0
end_mutex_group
begin_mutex_group
bw
2
1 71
35 0
end_mutex_group
begin_mutex_group
bw
2
1 71
37 0
end_mutex_group
begin_mutex_group
bw
2
1 71
39 0
end_mutex_group
begin_mutex_group
bw
2
1 71
41 0
end_mutex_group
begin_mutex_group
bw
2
1 71
43 0
end_mutex_group
begin_mutex_group
bw
2
1 71
45 0
end_mutex_group
begin_mutex_group
bw
2
1 71
47 0
end_mutex_group
begin_mutex_group
bw
2
1 71
49 0
end_mutex_group
begin_mutex_group
bw
2
1 71
51 0
end_mutex_group
begin_mutex_group
bw
2
1 71
53 0
end_mutex_group
begin_mutex_group
bw
2
1 71
55 0
end_mutex_group
begin_mutex_group
bw
2
1 71
57 0
end_mutex_group
begin_mutex_group
bw
2
1 71
59 0
end_mutex_group
begin_mutex_group
bw
2
1 71
61 0
end_mutex_group
begin_mutex_group
bw
2
1 71
63 0
end_mutex_group
begin_mutex_group
bw
2
1 71
65 0
end_mutex_group
begin_mutex_group
bw
2
1 71
67 0
end_mutex_group
begin_mutex_group
bw
2
1 71
69 0
end_mutex_group
begin_mutex_group
bw
2
1 71
71 0
end_mutex_group
begin_mutex_group
bw
2
1 71
73 0
end_mutex_group
begin_mutex_group
bw
2
1 71
75 0
end_mutex_group
begin_mutex_group
bw
2
1 71
77 0
end_mutex_group
begin_mutex_group
bw
2
1 71
79 0
end_mutex_group
begin_mutex_group
bw
2
1 71
81 0
end_mutex_group
begin_mutex_group
bw
2
1 71
83 0
end_mutex_group
begin_mutex_group
bw
2
1 71
85 0
end_mutex_group
begin_mutex_group
bw
2
1 71
87 0
end_mutex_group
begin_mutex_group
bw
2
1 71
89 0
end_mutex_group
begin_mutex_group
bw
2
1 71
91 0
end_mutex_group
begin_mutex_group
bw
2
1 71
93 0
end_mutex_group
begin_mutex_group
bw
2
1 71
95 0
end_mutex_group
begin_mutex_group
bw
2
1 71
97 0
end_mutex_group
begin_mutex_group
bw
2
1 71
99 0
end_mutex_group
begin_mutex_group
bw
2
1 71
101 0
end_mutex_group
begin_mutex_group
bw
2
1 71
103 0
end_mutex_group
begin_mutex_group
bw
2
1 71
105 0
end_mutex_group
begin_mutex_group
bw
2
1 71
107 0
end_mutex_group
begin_mutex_group
bw
2
1 71
109 0
end_mutex_group
begin_mutex_group
bw
2
1 71
111 0
end_mutex_group
begin_mutex_group
bw
2
1 71
113 0
end_mutex_group
begin_mutex_group
bw
2
1 71
115 0
end_mutex_group
begin_mutex_group
bw
2
1 71
117 0
end_mutex_group
begin_mutex_group
bw
2
1 71
119 0
end_mutex_group
begin_mutex_group
bw
2
1 71
121 0
end_mutex_group
begin_mutex_group
bw
2
1 71
123 0
end_mutex_group
begin_mutex_group
bw
2
1 71
125 0
end_mutex_group
begin_mutex_group
bw
2
1 71
127 0
end_mutex_group
begin_mutex_group
bw
2
1 71
129 0
end_mutex_group
begin_mutex_group
bw
2
1 71
131 0
end_mutex_group
begin_mutex_group
bw
2
1 71
133 0
end_mutex_group
begin_mutex_group
bw
2
1 71
135 0
end_mutex_group
begin_mutex_group
bw
2
1 71
137 0
end_mutex_group
begin_mutex_group
bw
2
1 71
139 0
end_mutex_group
begin_mutex_group
bw
2
1 71
141 0
end_mutex_group
begin_mutex_group
bw
2
1 71
143 0
end_mutex_group
begin_mutex_group
bw
2
1 71
145 0
end_mutex_group
begin_mutex_group
bw
2
1 71
147 0
end_mutex_group
begin_mutex_group
bw
2
1 71
149 0
end_mutex_group
begin_mutex_group
bw
2
1 72
3 0
end_mutex_group
begin_mutex_group
bw
2
1 72
5 0
end_mutex_group
begin_mutex_group
bw
2
1 72
7 0
end_mutex_group
begin_mutex_group
bw
2
1 72
9 0
end_mutex_group
begin_mutex_group
bw
2
1 72
11 0
end_mutex_group
begin_mutex_group
bw
2
1 72
13 0
end_mutex_group
begin_mutex_group
bw
2
1 72
15 0
end_mutex_group
begin_mutex_group
bw
2
1 72
17 0
end_mutex_group
begin_mutex_group
bw
2
1 72
19 0
end_mutex_group
begin_mutex_group
bw
2
1 72
21 0
end_mutex_group
begin_mutex_group
bw
2
1 72
23 0
end_mutex_group
begin_mutex_group
bw
2
1 72
25 0
end_mutex_group
begin_mutex_group
bw
2
1 72
27 0
end_mutex_group
begin_mutex_group
bw
2
1 72
29 0
end_mutex_group
begin_mutex_group
bw
2
1 72
31 0
end_mutex_group
begin_mutex_group
bw
2
1 72
33 0
end_mutex_group
begin_mutex_group
bw
2
1 72
35 0
end_mutex_group
begin_mutex_group
bw
2
1 72
37 0
end_mutex_group
begin_mutex_group
bw
2
1 72
39 0
end_mutex_group
begin_mutex_group
bw
2
1 72
41 0
end_mutex_group
begin_mutex_group
bw
2
1 72
43 0
end_mutex_group
begin_mutex_group
bw
2
1 72
45 0
end_mutex_group
begin_mutex_group
bw
2
1 72
47 0
end_mutex_group
begin_mutex_group
bw
2
1 72
49 0
end_mutex_group
begin_mutex_group
bw
2
1 72
51 0
end_mutex_group
begin_mutex_group
bw
2
1 72
53 0
end_mutex_group
begin_mutex_group
bw
2
1 72
55 0
end_mutex_group
begin_mutex_group
bw
2
1 72
57 0
end_mutex_group
begin_mutex_group
bw
2
1 72
59 0
end_mutex_group
begin_mutex_group
bw
2
1 72
61 0
end_mutex_group
begin_mutex_group
bw
2
1 72
63 0
end_mutex_group
begin_mutex_group
bw
2
1 72
65 0
end_mutex_group
begin_mutex_group
bw
2
1 72
67 0
end_mutex_group
begin_mutex_group
bw
2
1 72
69 0
end_mutex_group
begin_mutex_group
bw
2
1 72
71 0
end_mutex_group
begin_mutex_group
bw
2
1 72
73 0
end_mutex_group
begin_mutex_group
bw
2
1 72
75 0
end_mutex_group
begin_mutex_group
bw
2
1 72
77 0
end_mutex_group
begin_mutex_group
bw
2
1 72
79 0
end_mutex_group
begin_mutex_group
bw
2
1 72
81 0
end_mutex_group
begin_mutex_group
bw
2
1 72
83 0
end_mutex_group
begin_mutex_group
bw
2
1 72
85 0
end_mutex_group
begin_mutex_group
bw
2
1 72
87 0
end_mutex_group
begin_mutex_group
bw
2
1 72
89 0
end_mutex_group
begin_mutex_group
bw
2
1 72
91 0
end_mutex_group
begin_mutex_group
bw
2
1 72
93 0
end_mutex_group
begin_mutex_group
bw
2
1 72
95 0
end_mutex_group
begin_mutex_group
bw
2
1 72
97 0
end_mutex_group
begin_mutex_group
bw
2
1 72
99 0
end_mutex_group
begin_mutex_group
bw
2
1 72
101 0
end_mutex_group
begin_mutex_group
bw
2
1 72
103 0
end_mutex_group
begin_mutex_group
bw
2
1 72
105 0
end_mutex_group
begin_mutex_group
bw
2
1 72
107 0
end_mutex_group
begin_mutex_group
bw
2
1 72
109 0
end_mutex_group
begin_mutex_group
bw
2
1 72
111 0
end_mutex_group
begin_mutex_group
bw
2
1 72
113 0
end_mutex_group
begin_mutex_group
bw
2
1 72
115 0
end_mutex_group
begin_mutex_group
bw
2
1 72
117 0
end_mutex_group
begin_mutex_group
bw
2
1 72
119 0
end_mutex_group
begin_mutex_group
bw
2
1 72
121 0
end_mutex_group
begin_mutex_group
bw
2
1 72
123 0
end_mutex_group
begin_mutex_group
bw
2
1 72
125 0
end_mutex_group
begin_mutex_group
bw
2
1 72
127 0
end_mutex_group
begin_mutex_group
bw
2
1 72
129 0
end_mutex_group
begin_mutex_group
bw
2
1 72
131 0
end_mutex_group
begin_mutex_group
bw
2
1 72
133 0
end_mutex_group
begin_mutex_group
bw
2
1 72
135 0
end_mutex_group
begin_mutex_group
bw
2
1 72
137 0
end_mutex_group
begin_mutex_group
bw
2
1 72
139 0
end_mutex_group
begin_mutex_group
bw
2
1 72
141 0
end_mutex_group
begin_mutex_group
bw
2
1 72
143 0
end_mutex_group
begin_mutex_group
bw
2
1 72
145 0
end_mutex_group
begin_mutex_group
bw
2
1 72
147 0
end_mutex_group
begin_mutex_group
bw
2
1 72
149 0
end_mutex_group
begin_mutex_group
bw
2
1 73
3 0
end_mutex_group
begin_mutex_group
bw
2
1 73
5 0
end_mutex_group
begin_mutex_group
bw
2
1 73
7 0
end_mutex_group
begin_mutex_group
bw
2
1 73
9 0
end_mutex_group
begin_mutex_group
bw
2
1 73
11 0
end_mutex_group
begin_mutex_group
bw
2
1 73
13 0
end_mutex_group
begin_mutex_group
bw
2
1 73
15 0
end_mutex_group
begin_mutex_group
bw
2
1 73
17 0
end_mutex_group
begin_mutex_group
bw
2
1 73
19 0
end_mutex_group
begin_mutex_group
bw
2
1 73
21 0
end_mutex_group
begin_mutex_group
bw
2
1 73
23 0
end_mutex_group
begin_mutex_group
bw
2
1 73
25 0
end_mutex_group
begin_mutex_group
bw
2
1 73
27 0
end_mutex_group
begin_mutex_group
bw
2
1 73
29 0
end_mutex_group
begin_mutex_group
bw
2
1 73
31 0
end_mutex_group
begin_mutex_group
bw
2
1 73
33 0
end_mutex_group
begin_mutex_group
bw
2
1 73
35 0
end_mutex_group
begin_mutex_group
bw
2
1 73
37 0
end_mutex_group
begin_mutex_group
bw
2
1 73
39 0
end_mutex_group
begin_mutex_group
bw
2
1 73
41 0
end_mutex_group
begin_mutex_group
bw
2
1 73
43 0
end_mutex_group
begin_mutex_group
bw
2
1 73
45 0
end_mutex_group
begin_mutex_group
bw
2
1 73
47 0
end_mutex_group
begin_mutex_group
bw
2
1 73
49 0
end_mutex_group
begin_mutex_group
bw
2
1 73
51 0
end_mutex_group
begin_mutex_group
bw
2
1 73
53 0
end_mutex_group
begin_mutex_group
bw
2
1 73
55 0
end_mutex_group
begin_mutex_group
bw
2
1 73
57 0
end_mutex_group
begin_mutex_group
bw
2
1 73
59 0
end_mutex_group
begin_mutex_group
bw
2
1 73
61 0
end_mutex_group
begin_mutex_group
bw
2
1 73
63 0
end_mutex_group
begin_mutex_group
bw
2
1 73
65 0
end_mutex_group
begin_mutex_group
bw
2
1 73
67 0
end_mutex_group
begin_mutex_group
bw
2
1 73
69 0
end_mutex_group
begin_mutex_group
bw
2
1 73
71 0
end_mutex_group
begin_mutex_group
bw
2
1 73
73 0
end_mutex_group
begin_mutex_group
bw
2
1 73
75 0
end_mutex_group
begin_mutex_group
bw
2
1 73
77 0
end_mutex_group
begin_mutex_group
bw
2
1 73
79 0
end_mutex_group
begin_mutex_group
bw
2
1 73
81 0
end_mutex_group
begin_mutex_group
bw
2
1 73
83 0
end_mutex_group
begin_mutex_group
bw
2
1 73
85 0
end_mutex_group
begin_mutex_group
bw
2
1 73
87 0
end_mutex_group
begin_mutex_group
bw
2
1 73
89 0
end_mutex_group
begin_mutex_group
bw
2
1 73
91 0
end_mutex_group
begin_mutex_group
bw
2
1 73
93 0
end_mutex_group
begin_mutex_group
bw
2
1 73
95 0
end_mutex_group
begin_mutex_group
bw
2
1 73
97 0
end_mutex_group
begin_mutex_group
bw
2
1 73
99 0
end_mutex_group
begin_mutex_group
bw
2
1 73
101 0
end_mutex_group
begin_mutex_group
bw
2
1 73
103 0
end_mutex_group
begin_mutex_group
bw
2
1 73
105 0
end_mutex_group
begin_mutex_group
bw
2
1 73
107 0
end_mutex_group
begin_mutex_group
bw
2
1 73
109 0
end_mutex_group
begin_mutex_group
bw
2
1 73
111 0
end_mutex_group
begin_mutex_group
bw
2
1 73
113 0
end_mutex_group
begin_mutex_group
bw
2
1 73
115 0
end_mutex_group
begin_mutex_group
bw
2
1 73
117 0
end_mutex_group
begin_mutex_group
bw
2
1 73
119 0
end_mutex_group
begin_mutex_group
bw
2
1 73
121 0
end_mutex_group
begin_mutex_group
bw
2
1 73
123 0
end_mutex_group
begin_mutex_group
bw
2
1 73
125 0
end_mutex_group
begin_mutex_group
bw
2
1 73
127 0
end_mutex_group
begin_mutex_group
bw
2
1 73
129 0
end_mutex_group
begin_mutex_group
bw
2
1 73
131 0
end_mutex_group
begin_mutex_group
bw
2
1 73
133 0
end_mutex_group
begin_mutex_group
bw
2
1 73
135 0
end_mutex_group
begin_mutex_group
bw
2
1 73
137 0
end_mutex_group
begin_mutex_group
bw
2
1 73
139 0
end_mutex_group
begin_mutex_group
bw
2
1 73
141 0
end_mutex_group
begin_mutex_group
bw
2
1 73
143 0
end_mutex_group
begin_mutex_group
bw
2
1 73
145 0
end_mutex_group
begin_mutex_group
bw
2
1 73
147 0
end_mutex_group
begin_mutex_group
bw
2
1 73
149 0
end_mutex_group
begin_mutex_group
bw
2
1 74
3 0
end_mutex_group
begin_mutex_group
bw
2
1 74
5 0
end_mutex_group
begin_mutex_group
bw
2
1 74
7 0
end_mutex_group
begin_mutex_group
bw
2
1 74
9 0
end_mutex_group
begin_mutex_group
bw
2
1 74
11 0
end_mutex_group
begin_mutex_group
bw
2
1 74
13 0
end_mutex_group
begin_mutex_group
bw
2
1 74
15 0
end_mutex_group
begin_mutex_group
bw
2
1 74
17 0
end_mutex_group
begin_mutex_group
bw
2
1 74
19 0
end_mutex_group
begin_mutex_group
bw
2
1 74
21 0
end_mutex_group
begin_mutex_group
bw
2
1 74
23 0
end_mutex_group
begin_mutex_group
bw
2
1 74
25 0
end_mutex_group
begin_mutex_group
bw
2
1 74
27 0
end_mutex_group
begin_mutex_group
bw
2
1 74
29 0
end_mutex_group
begin_mutex_group
bw
2
1 74
31 0
end_mutex_group
begin_mutex_group
bw
2
1 74
33 0
end_mutex_group
begin_mutex_group
bw
2
1 74
35 0
end_mutex_group
begin_mutex_group
bw
2
1 74
37 0
end_mutex_group
begin_mutex_group
bw
2
1 74
39 0
end_mutex_group
begin_mutex_group
bw
2
1 74
41 0
end_mutex_group
begin_mutex_group
bw
2
1 74
43 0
end_mutex_group
begin_mutex_group
bw
2
1 74
45 0
end_mutex_group
begin_mutex_group
bw
2
1 74
47 0
end_mutex_group
begin_mutex_group
bw
2
1 74
49 0
end_mutex_group
begin_mutex_group
bw
2
1 74
51 0
end_mutex_group
begin_mutex_group
bw
2
1 74
53 0
end_mutex_group
begin_mutex_group
bw
2
1 74
55 0
end_mutex_group
begin_mutex_group
bw
2
1 74
57 0
end_mutex_group
begin_mutex_group
bw
2
1 74
59 0
end_mutex_group
begin_mutex_group
bw
2
1 74
61 0
end_mutex_group
begin_mutex_group
bw
2
1 74
63 0
end_mutex_group
begin_mutex_group
bw
2
1 74
65 0
end_mutex_group
begin_mutex_group
bw
2
1 74
67 0
end_mutex_group
begin_mutex_group
bw
2
1 74
69 0
end_mutex_group
begin_mutex_group
bw
2
1 74
71 0
end_mutex_group
begin_mutex_group
bw
2
1 74
73 0
end_mutex_group
begin_mutex_group
bw
2
1 74
75 0
end_mutex_group
begin_mutex_group
bw
2
1 74
77 0
end_mutex_group
begin_mutex_group
bw
2
1 74
79 0
end_mutex_group
begin_mutex_group
bw
2
1 74
81 0
end_mutex_group
begin_mutex_group
bw
2
1 74
83 0
end_mutex_group
begin_mutex_group
bw
2
1 74
85 0
end_mutex_group
begin_mutex_group
bw
2
1 74
87 0
end_mutex_group
begin_mutex_group
bw
2
1 74
89 0
end_mutex_group
begin_mutex_group
bw
2
1 74
91 0
end_mutex_group
begin_mutex_group
bw
2
1 74
93 0
end_mutex_group
begin_mutex_group
bw
2
1 74
95 0
end_mutex_group
begin_mutex_group
bw
2
1 74
97 0
end_mutex_group
begin_mutex_group
bw
2
1 74
99 0
end_mutex_group
begin_mutex_group
bw
2
1 74
101 0
end_mutex_group
begin_mutex_group
bw
2
1 74
103 0
end_mutex_group
begin_mutex_group
bw
2
1 74
105 0
end_mutex_group
begin_mutex_group
bw
2
1 74
107 0
end_mutex_group
begin_mutex_group
bw
2
1 74
109 0
end_mutex_group
begin_mutex_group
bw
2
1 74
111 0
end_mutex_group
begin_mutex_group
bw
2
1 74
113 0
end_mutex_group
begin_mutex_group
bw
2
1 74
115 0
end_mutex_group
begin_mutex_group
bw
2
1 74
117 0
end_mutex_group
begin_mutex_group
bw
2
1 74
119 0
end_mutex_group
begin_mutex_group
bw
2
1 74
121 0
end_mutex_group
begin_mutex_group
bw
2
1 74
123 0
end_mutex_group
begin_mutex_group
bw
2
1 74
125 0
end_mutex_group
begin_mutex_group
bw
2
1 74
127 0
end_mutex_group
begin_mutex_group
bw
2
1 74
129 0
end_mutex_group
begin_mutex_group
bw
2
1 74
131 0
end_mutex_group
begin_mutex_group
bw
2
1 74
133 0
end_mutex_group
begin_mutex_group
bw
2
1 74
135 0
end_mutex_group
begin_mutex_group
bw
2
1 74
137 0
end_mutex_group
begin_mutex_group
bw
2
1 74
139 0
end_mutex_group
begin_mutex_group
bw
2
1 74
141 0
end_mutex_group
begin_mutex_group
bw
2
1 74
143 0
end_mutex_group
begin_mutex_group
bw
2
1 74
145 0
end_mutex_group
begin_mutex_group
bw
2
1 74
147 0
end_mutex_group
begin_mutex_group
bw
2
1 74
149 0
end_mutex_group
begin_mutex_group
bw
2
1 75
3 0
end_mutex_group
begin_mutex_group
bw
2
1 75
5 0
end_mutex_group
begin_mutex_group
bw
2
1 75
7 0
end_mutex_group
begin_mutex_group
bw
2
1 75
9 0
end_mutex_group
begin_mutex_group
bw
2
1 75
11 0
end_mutex_group
begin_mutex_group
bw
2
1 75
13 0
end_mutex_group
begin_mutex_group
bw
2
1 75
15 0
end_mutex_group
begin_mutex_group
bw
2
1 75
17 0
end_mutex_group
begin_mutex_group
bw
2
1 75
19 0
end_mutex_group
begin_mutex_group
bw
2
1 75
21 0
end_mutex_group
begin_mutex_group
bw
2
1 75
23 0
end_mutex_group
begin_mutex_group
bw
2
1 75
25 0
end_mutex_group
begin_mutex_group
bw
2
1 75
27 0
end_mutex_group
begin_mutex_group
bw
2
1 75
29 0
end_mutex_group
begin_mutex_group
bw
2
1 75
31 0
end_mutex_group
begin_mutex_group
bw
2
1 75
33 0
end_mutex_group
begin_mutex_group
bw
2
1 75
35 0
end_mutex_group
begin_mutex_group
bw
2
1 75
37 0
end_mutex_group
begin_mutex_group
bw
2
1 75
39 0
end_mutex_group
begin_mutex_group
bw
2
1 75
41 0
end_mutex_group
begin_mutex_group
bw
2
1 75
43 0
end_mutex_group
begin_mutex_group
bw
2
1 75
45 0
end_mutex_group
begin_mutex_group
bw
2
1 75
47 0
end_mutex_group
begin_mutex_group
bw
2
1 75
49 0
end_mutex_group
begin_mutex_group
bw
2
1 75
51 0
end_mutex_group
begin_mutex_group
bw
2
1 75
53 0
end_mutex_group
begin_mutex_group
bw
2
1 75
55 0
end_mutex_group
begin_mutex_group
bw
2
1 75
57 0
end_mutex_group
begin_mutex_group
bw
2
1 75
59 0
end_mutex_group
begin_mutex_group
bw
2
1 75
61 0
end_mutex_group
begin_mutex_group
bw
2
1 75
63 0
end_mutex_group
begin_mutex_group
bw
2
1 75
65 0
end_mutex_group
begin_mutex_group
bw
2
1 75
67 0
end_mutex_group
begin_mutex_group
bw
2
1 75
69 0
end_mutex_group
begin_mutex_group
bw
2
1 75
71 0
end_mutex_group
begin_mutex_group
bw
2
1 75
73 0
end_mutex_group
begin_mutex_group
bw
2
1 75
75 0
end_mutex_group
begin_mutex_group
bw
2
1 75
77 0
end_mutex_group
begin_mutex_group
bw
2
1 75
79 0
end_mutex_group
begin_mutex_group
bw
2
1 75
81 0
end_mutex_group
begin_mutex_group
bw
2
1 75
83 0
end_mutex_group
begin_mutex_group
bw
2
1 75
85 0
end_mutex_group
begin_mutex_group
bw
2
1 75
87 0
end_mutex_group
begin_mutex_group
bw
2
1 75
89 0
end_mutex_group
begin_mutex_group
bw
2
1 75
91 0
end_mutex_group
begin_mutex_group
bw
2
1 75
93 0
end_mutex_group
begin_mutex_group
bw
2
1 75
95 0
end_mutex_group
begin_mutex_group
bw
2
1 75
97 0
end_mutex_group
begin_mutex_group
bw
2
1 75
99 0
end_mutex_group
begin_mutex_group
bw
2
1 75
101 0
end_mutex_group
begin_mutex_group
bw
2
1 75
103 0
end_mutex_group
begin_mutex_group
bw
2
1 75
105 0
end_mutex_group
begin_mutex_group
bw
2
1 75
107 0
end_mutex_group
begin_mutex_group
bw
2
1 75
109 0
end_mutex_group
begin_mutex_group
bw
2
1 75
111 0
end_mutex_group
begin_mutex_group
bw
2
1 75
113 0
end_mutex_group
begin_mutex_group
bw
2
1 75
115 0
end_mutex_group
begin_mutex_group
bw
2
1 75
117 0
end_mutex_group
begin_mutex_group
bw
2
1 75
119 0
end_mutex_group
begin_mutex_group
bw
2
1 75
121 0
end_mutex_group
begin_mutex_group
bw
2
1 75
123 0
end_mutex_group
begin_mutex_group
bw
2
1 75
125 0
end_mutex_group
begin_mutex_group
bw
2
1 75
127 0
end_mutex_group
begin_mutex_group
bw
2
1 75
129 0
end_mutex_group
begin_mutex_group
bw
2
1 75
131 0
end_mutex_group
begin_mutex_group
bw
2
1 75
133 0
end_mutex_group
begin_mutex_group
bw
2
1 75
135 0
end_mutex_group
begin_mutex_group
bw
2
1 75
137 0
end_mutex_group
begin_mutex_group
bw
2
1 75
139 0
end_mutex_group
begin_mutex_group
bw
2
1 75
141 0
end_mutex_group
begin_mutex_group
bw
2
1 75
143 0
end_mutex_group
begin_mutex_group
bw
2
1 75
145 0
end_mutex_group
begin_mutex_group
bw
2
1 75
147 0
end_mutex_group
begin_mutex_group
bw
2
1 75
149 0
end_mutex_group
begin_state
1
38
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
end_state
begin_goal
75
1 0
3 0
5 0
7 0
9 0
11 0
13 0
15 0
17 0
19 0
21 0
23 0
25 0
27 0
29 0
31 0
33 0
35 0
37 0
39 0
41 0
43 0
45 0
47 0
49 0
51 0
53 0
55 0
57 0
59 0
61 0
63 0
65 0
67 0
69 0
71 0
73 0
75 0
77 0
79 0
81 0
83 0
85 0
87 0
89 0
91 0
93 0
95 0
97 0
99 0
101 0
103 0
105 0
107 0
109 0
111 0
113 0
115 0
117 0
119 0
121 0
123 0
125 0
127 0
129 0
131 0
133 0
135 0
137 0
139 0
141 0
143 0
145 0
147 0
149 0
end_goal
1037
begin_operator
collect p11
2
0 0
2 0
1
0 3 -1 0
0
end_operator
begin_operator
collect p12
2
0 0
4 0
1
0 5 -1 0
0
end_operator
begin_operator
collect p123
2
0 0
6 0
1
0 7 -1 0
0
end_operator
begin_operator
collect p124
2
0 0
8 0
1
0 9 -1 0
0
end_operator
begin_operator
collect p13
2
0 0
10 0
1
0 11 -1 0
0
end_operator
begin_operator
collect p14
2
0 0
12 0
1
0 13 -1 0
0
end_operator
begin_operator
collect p148
2
0 0
14 0
1
0 15 -1 0
0
end_operator
begin_operator
collect p149
2
0 0
16 0
1
0 17 -1 0
0
end_operator
begin_operator
collect p15
2
0 0
18 0
1
0 19 -1 0
0
end_operator
begin_operator
collect p150
2
0 0
20 0
1
0 21 -1 0
0
end_operator
begin_operator
collect p16
2
0 0
22 0
1
0 23 -1 0
0
end_operator
begin_operator
collect p17
2
0 0
24 0
1
0 25 -1 0
0
end_operator
begin_operator
collect p174
2
0 0
26 0
1
0 27 -1 0
0
end_operator
begin_operator
collect p175
2
0 0
28 0
1
0 29 -1 0
0
end_operator
begin_operator
collect p18
2
0 0
30 0
1
0 31 -1 0
0
end_operator
begin_operator
collect p19
2
0 0
32 0
1
0 33 -1 0
0
end_operator
begin_operator
collect p199
2
0 0
34 0
1
0 35 -1 0
0
end_operator
begin_operator
collect p20
2
0 0
36 0
1
0 37 -1 0
0
end_operator
begin_operator
collect p200
2
0 0
38 0
1
0 39 -1 0
0
end_operator
begin_operator
collect p21
2
0 0
40 0
1
0 41 -1 0
0
end_operator
begin_operator
collect p22
2
0 0
42 0
1
0 43 -1 0
0
end_operator
begin_operator
collect p224
2
0 0
44 0
1
0 45 -1 0
0
end_operator
begin_operator
collect p225
2
0 0
46 0
1
0 47 -1 0
0
end_operator
begin_operator
collect p23
2
0 0
48 0
1
0 49 -1 0
0
end_operator
begin_operator
collect p24
2
0 0
50 0
1
0 51 -1 0
0
end_operator
begin_operator
collect p249
2
0 0
52 0
1
0 53 -1 0
0
end_operator
begin_operator
collect p250
2
0 0
54 0
1
0 55 -1 0
0
end_operator
begin_operator
collect p274
2
0 0
56 0
1
0 57 -1 0
0
end_operator
begin_operator
collect p275
2
0 0
58 0
1
0 59 -1 0
0
end_operator
begin_operator
collect p298
2
0 0
60 0
1
0 61 -1 0
0
end_operator
begin_operator
collect p299
2
0 0
62 0
1
0 63 -1 0
0
end_operator
begin_operator
collect p300
2
0 0
64 0
1
0 65 -1 0
0
end_operator
begin_operator
collect p323
2
0 0
66 0
1
0 67 -1 0
0
end_operator
begin_operator
collect p324
2
0 0
68 0
1
0 69 -1 0
0
end_operator
begin_operator
collect p325
2
0 0
70 0
1
0 71 -1 0
0
end_operator
begin_operator
collect p348
2
0 0
72 0
1
0 73 -1 0
0
end_operator
begin_operator
collect p349
2
0 0
74 0
1
0 75 -1 0
0
end_operator
begin_operator
collect p372
2
0 0
76 0
1
0 77 -1 0
0
end_operator
begin_operator
collect p373
2
0 0
78 0
1
0 79 -1 0
0
end_operator
begin_operator
collect p374
2
0 0
80 0
1
0 81 -1 0
0
end_operator
begin_operator
collect p380
2
0 0
82 0
1
0 83 -1 0
0
end_operator
begin_operator
collect p395
2
0 0
84 0
1
0 85 -1 0
0
end_operator
begin_operator
collect p396
2
0 0
86 0
1
0 87 -1 0
0
end_operator
begin_operator
collect p397
2
0 0
88 0
1
0 89 -1 0
0
end_operator
begin_operator
collect p398
2
0 0
90 0
1
0 91 -1 0
0
end_operator
begin_operator
collect p399
2
0 0
92 0
1
0 93 -1 0
0
end_operator
begin_operator
collect p407
2
0 0
94 0
1
0 95 -1 0
0
end_operator
begin_operator
collect p408
2
0 0
96 0
1
0 97 -1 0
0
end_operator
begin_operator
collect p409
2
0 0
98 0
1
0 99 -1 0
0
end_operator
begin_operator
collect p410
2
0 0
100 0
1
0 101 -1 0
0
end_operator
begin_operator
collect p411
2
0 0
102 0
1
0 103 -1 0
0
end_operator
begin_operator
collect p412
2
0 0
104 0
1
0 105 -1 0
0
end_operator
begin_operator
collect p413
2
0 0
106 0
1
0 107 -1 0
0
end_operator
begin_operator
collect p414
2
0 0
108 0
1
0 109 -1 0
0
end_operator
begin_operator
collect p415
2
0 0
110 0
1
0 111 -1 0
0
end_operator
begin_operator
collect p416
2
0 0
112 0
1
0 113 -1 0
0
end_operator
begin_operator
collect p417
2
0 0
114 0
1
0 115 -1 0
0
end_operator
begin_operator
collect p418
2
0 0
116 0
1
0 117 -1 0
0
end_operator
begin_operator
collect p419
2
0 0
118 0
1
0 119 -1 0
0
end_operator
begin_operator
collect p420
2
0 0
120 0
1
0 121 -1 0
0
end_operator
begin_operator
collect p421
2
0 0
122 0
1
0 123 -1 0
0
end_operator
begin_operator
collect p422
2
0 0
124 0
1
0 125 -1 0
0
end_operator
begin_operator
collect p423
2
0 0
126 0
1
0 127 -1 0
0
end_operator
begin_operator
collect p424
2
0 0
128 0
1
0 129 -1 0
0
end_operator
begin_operator
collect p45
2
0 0
130 0
1
0 131 -1 0
0
end_operator
begin_operator
collect p46
2
0 0
132 0
1
0 133 -1 0
0
end_operator
begin_operator
collect p47
2
0 0
134 0
1
0 135 -1 0
0
end_operator
begin_operator
collect p48
2
0 0
136 0
1
0 137 -1 0
0
end_operator
begin_operator
collect p49
2
0 0
138 0
1
0 139 -1 0
0
end_operator
begin_operator
collect p72
2
0 0
140 0
1
0 141 -1 0
0
end_operator
begin_operator
collect p73
2
0 0
142 0
1
0 143 -1 0
0
end_operator
begin_operator
collect p74
2
0 0
144 0
1
0 145 -1 0
0
end_operator
begin_operator
collect p98
2
0 0
146 0
1
0 147 -1 0
0
end_operator
begin_operator
collect p99
2
0 0
148 0
1
0 149 -1 0
0
end_operator
begin_operator
end 
0
1
0 0 1 0
0
end_operator
begin_operator
forgo p11
1
0 0
1
0 3 -1 0
302
end_operator
begin_operator
forgo p12
1
0 0
1
0 5 -1 0
336
end_operator
begin_operator
forgo p123
1
0 0
1
0 7 -1 0
290
end_operator
begin_operator
forgo p124
1
0 0
1
0 9 -1 0
382
end_operator
begin_operator
forgo p13
1
0 0
1
0 11 -1 0
351
end_operator
begin_operator
forgo p14
1
0 0
1
0 13 -1 0
358
end_operator
begin_operator
forgo p148
1
0 0
1
0 15 -1 0
281
end_operator
begin_operator
forgo p149
1
0 0
1
0 17 -1 0
374
end_operator
begin_operator
forgo p15
1
0 0
1
0 19 -1 0
362
end_operator
begin_operator
forgo p150
1
0 0
1
0 21 -1 0
301
end_operator
begin_operator
forgo p16
1
0 0
1
0 23 -1 0
364
end_operator
begin_operator
forgo p17
1
0 0
1
0 25 -1 0
366
end_operator
begin_operator
forgo p174
1
0 0
1
0 27 -1 0
369
end_operator
begin_operator
forgo p175
1
0 0
1
0 29 -1 0
334
end_operator
begin_operator
forgo p18
1
0 0
1
0 31 -1 0
369
end_operator
begin_operator
forgo p19
1
0 0
1
0 33 -1 0
373
end_operator
begin_operator
forgo p199
1
0 0
1
0 35 -1 0
367
end_operator
begin_operator
forgo p20
1
0 0
1
0 37 -1 0
382
end_operator
begin_operator
forgo p200
1
0 0
1
0 39 -1 0
348
end_operator
begin_operator
forgo p21
1
0 0
1
0 41 -1 0
397
end_operator
begin_operator
forgo p22
1
0 0
1
0 43 -1 0
424
end_operator
begin_operator
forgo p224
1
0 0
1
0 45 -1 0
367
end_operator
begin_operator
forgo p225
1
0 0
1
0 47 -1 0
353
end_operator
begin_operator
forgo p23
1
0 0
1
0 49 -1 0
466
end_operator
begin_operator
forgo p24
1
0 0
1
0 51 -1 0
518
end_operator
begin_operator
forgo p249
1
0 0
1
0 53 -1 0
367
end_operator
begin_operator
forgo p250
1
0 0
1
0 55 -1 0
352
end_operator
begin_operator
forgo p274
1
0 0
1
0 57 -1 0
369
end_operator
begin_operator
forgo p275
1
0 0
1
0 59 -1 0
345
end_operator
begin_operator
forgo p298
1
0 0
1
0 61 -1 0
281
end_operator
begin_operator
forgo p299
1
0 0
1
0 63 -1 0
374
end_operator
begin_operator
forgo p300
1
0 0
1
0 65 -1 0
328
end_operator
begin_operator
forgo p323
1
0 0
1
0 67 -1 0
290
end_operator
begin_operator
forgo p324
1
0 0
1
0 69 -1 0
382
end_operator
begin_operator
forgo p325
1
0 0
1
0 71 -1 0
293
end_operator
begin_operator
forgo p348
1
0 0
1
0 73 -1 0
308
end_operator
begin_operator
forgo p349
1
0 0
1
0 75 -1 0
397
end_operator
begin_operator
forgo p372
1
0 0
1
0 77 -1 0
284
end_operator
begin_operator
forgo p373
1
0 0
1
0 79 -1 0
341
end_operator
begin_operator
forgo p374
1
0 0
1
0 81 -1 0
424
end_operator
begin_operator
forgo p380
1
0 0
1
0 83 -1 0
294
end_operator
begin_operator
forgo p395
1
0 0
1
0 85 -1 0
290
end_operator
begin_operator
forgo p396
1
0 0
1
0 87 -1 0
308
end_operator
begin_operator
forgo p397
1
0 0
1
0 89 -1 0
340
end_operator
begin_operator
forgo p398
1
0 0
1
0 91 -1 0
394
end_operator
begin_operator
forgo p399
1
0 0
1
0 93 -1 0
466
end_operator
begin_operator
forgo p407
1
0 0
1
0 95 -1 0
315
end_operator
begin_operator
forgo p408
1
0 0
1
0 97 -1 0
343
end_operator
begin_operator
forgo p409
1
0 0
1
0 99 -1 0
354
end_operator
begin_operator
forgo p410
1
0 0
1
0 101 -1 0
360
end_operator
begin_operator
forgo p411
1
0 0
1
0 103 -1 0
362
end_operator
begin_operator
forgo p412
1
0 0
1
0 105 -1 0
363
end_operator
begin_operator
forgo p413
1
0 0
1
0 107 -1 0
364
end_operator
begin_operator
forgo p414
1
0 0
1
0 109 -1 0
364
end_operator
begin_operator
forgo p415
1
0 0
1
0 111 -1 0
365
end_operator
begin_operator
forgo p416
1
0 0
1
0 113 -1 0
365
end_operator
begin_operator
forgo p417
1
0 0
1
0 115 -1 0
367
end_operator
begin_operator
forgo p418
1
0 0
1
0 117 -1 0
369
end_operator
begin_operator
forgo p419
1
0 0
1
0 119 -1 0
373
end_operator
begin_operator
forgo p420
1
0 0
1
0 121 -1 0
382
end_operator
begin_operator
forgo p421
1
0 0
1
0 123 -1 0
397
end_operator
begin_operator
forgo p422
1
0 0
1
0 125 -1 0
424
end_operator
begin_operator
forgo p423
1
0 0
1
0 127 -1 0
466
end_operator
begin_operator
forgo p424
1
0 0
1
0 129 -1 0
518
end_operator
begin_operator
forgo p45
1
0 0
1
0 131 -1 0
290
end_operator
begin_operator
forgo p46
1
0 0
1
0 133 -1 0
308
end_operator
begin_operator
forgo p47
1
0 0
1
0 135 -1 0
340
end_operator
begin_operator
forgo p48
1
0 0
1
0 137 -1 0
394
end_operator
begin_operator
forgo p49
1
0 0
1
0 139 -1 0
466
end_operator
begin_operator
forgo p72
1
0 0
1
0 141 -1 0
284
end_operator
begin_operator
forgo p73
1
0 0
1
0 143 -1 0
340
end_operator
begin_operator
forgo p74
1
0 0
1
0 145 -1 0
424
end_operator
begin_operator
forgo p98
1
0 0
1
0 147 -1 0
308
end_operator
begin_operator
forgo p99
1
0 0
1
0 149 -1 0
397
end_operator
begin_operator
goto p0 p11
1
0 1
1
0 1 0 1
90
end_operator
begin_operator
goto p0 p12
1
0 1
1
0 1 0 2
98
end_operator
begin_operator
goto p0 p123
1
0 1
1
0 1 0 3
194
end_operator
begin_operator
goto p0 p124
1
0 1
1
0 1 0 4
202
end_operator
begin_operator
goto p0 p13
1
0 1
1
0 1 0 5
106
end_operator
begin_operator
goto p0 p14
1
0 1
1
0 1 0 6
115
end_operator
begin_operator
goto p0 p148
1
0 1
1
0 1 0 7
195
end_operator
begin_operator
goto p0 p149
1
0 1
1
0 1 0 8
203
end_operator
begin_operator
goto p0 p15
1
0 1
1
0 1 0 9
123
end_operator
begin_operator
goto p0 p150
1
0 1
1
0 1 0 10
49
end_operator
begin_operator
goto p0 p16
1
0 1
1
0 1 0 11
131
end_operator
begin_operator
goto p0 p17
1
0 1
1
0 1 0 12
139
end_operator
begin_operator
goto p0 p174
1
0 1
1
0 1 0 13
205
end_operator
begin_operator
goto p0 p175
1
0 1
1
0 1 0 14
57
end_operator
begin_operator
goto p0 p18
1
0 1
1
0 1 0 15
147
end_operator
begin_operator
goto p0 p19
1
0 1
1
0 1 0 16
156
end_operator
begin_operator
goto p0 p199
1
0 1
1
0 1 0 17
206
end_operator
begin_operator
goto p0 p20
1
0 1
1
0 1 0 18
164
end_operator
begin_operator
goto p0 p200
1
0 1
1
0 1 0 19
66
end_operator
begin_operator
goto p0 p21
1
0 1
1
0 1 0 20
172
end_operator
begin_operator
goto p0 p22
1
0 1
1
0 1 0 21
180
end_operator
begin_operator
goto p0 p224
1
0 1
1
0 1 0 22
207
end_operator
begin_operator
goto p0 p225
1
0 1
1
0 1 0 23
74
end_operator
begin_operator
goto p0 p23
1
0 1
1
0 1 0 24
188
end_operator
begin_operator
goto p0 p24
1
0 1
1
0 1 0 25
197
end_operator
begin_operator
goto p0 p249
1
0 1
1
0 1 0 26
210
end_operator
begin_operator
goto p0 p250
1
0 1
1
0 1 0 27
82
end_operator
begin_operator
goto p0 p274
1
0 1
1
0 1 0 28
214
end_operator
begin_operator
goto p0 p275
1
0 1
1
0 1 0 29
90
end_operator
begin_operator
goto p0 p298
1
0 1
1
0 1 0 30
209
end_operator
begin_operator
goto p0 p299
1
0 1
1
0 1 0 31
217
end_operator
begin_operator
goto p0 p300
1
0 1
1
0 1 0 32
98
end_operator
begin_operator
goto p0 p323
1
0 1
1
0 1 0 33
213
end_operator
begin_operator
goto p0 p324
1
0 1
1
0 1 0 34
220
end_operator
begin_operator
goto p0 p325
1
0 1
1
0 1 0 35
106
end_operator
begin_operator
goto p0 p348
1
0 1
1
0 1 0 36
218
end_operator
begin_operator
goto p0 p349
1
0 1
1
0 1 0 37
225
end_operator
begin_operator
goto p0 p353
1
0 1
1
0 1 0 38
119
end_operator
begin_operator
goto p0 p372
1
0 1
1
0 1 0 39
216
end_operator
begin_operator
goto p0 p373
1
0 1
1
0 1 0 40
223
end_operator
begin_operator
goto p0 p374
1
0 1
1
0 1 0 41
230
end_operator
begin_operator
goto p0 p380
1
0 1
1
0 1 0 42
130
end_operator
begin_operator
goto p0 p395
1
0 1
1
0 1 0 43
207
end_operator
begin_operator
goto p0 p396
1
0 1
1
0 1 0 44
214
end_operator
begin_operator
goto p0 p397
1
0 1
1
0 1 0 45
221
end_operator
begin_operator
goto p0 p398
1
0 1
1
0 1 0 46
228
end_operator
begin_operator
goto p0 p399
1
0 1
1
0 1 0 47
234
end_operator
begin_operator
goto p0 p407
1
0 1
1
0 1 0 48
143
end_operator
begin_operator
goto p0 p408
1
0 1
1
0 1 0 49
147
end_operator
begin_operator
goto p0 p409
1
0 1
1
0 1 0 50
151
end_operator
begin_operator
goto p0 p410
1
0 1
1
0 1 0 51
156
end_operator
begin_operator
goto p0 p411
1
0 1
1
0 1 0 52
161
end_operator
begin_operator
goto p0 p412
1
0 1
1
0 1 0 53
166
end_operator
begin_operator
goto p0 p413
1
0 1
1
0 1 0 54
171
end_operator
begin_operator
goto p0 p414
1
0 1
1
0 1 0 55
176
end_operator
begin_operator
goto p0 p415
1
0 1
1
0 1 0 56
180
end_operator
begin_operator
goto p0 p416
1
0 1
1
0 1 0 57
185
end_operator
begin_operator
goto p0 p417
1
0 1
1
0 1 0 58
192
end_operator
begin_operator
goto p0 p418
1
0 1
1
0 1 0 59
199
end_operator
begin_operator
goto p0 p419
1
0 1
1
0 1 0 60
206
end_operator
begin_operator
goto p0 p420
1
0 1
1
0 1 0 61
212
end_operator
begin_operator
goto p0 p421
1
0 1
1
0 1 0 62
219
end_operator
begin_operator
goto p0 p422
1
0 1
1
0 1 0 63
226
end_operator
begin_operator
goto p0 p423
1
0 1
1
0 1 0 64
232
end_operator
begin_operator
goto p0 p424
1
0 1
1
0 1 0 65
239
end_operator
begin_operator
goto p0 p45
1
0 1
1
0 1 0 66
165
end_operator
begin_operator
goto p0 p46
1
0 1
1
0 1 0 67
173
end_operator
begin_operator
goto p0 p47
1
0 1
1
0 1 0 68
182
end_operator
begin_operator
goto p0 p48
1
0 1
1
0 1 0 69
190
end_operator
begin_operator
goto p0 p49
1
0 1
1
0 1 0 70
198
end_operator
begin_operator
goto p0 p72
1
0 1
1
0 1 0 71
183
end_operator
begin_operator
goto p0 p73
1
0 1
1
0 1 0 72
191
end_operator
begin_operator
goto p0 p74
1
0 1
1
0 1 0 73
199
end_operator
begin_operator
goto p0 p98
1
0 1
1
0 1 0 74
192
end_operator
begin_operator
goto p0 p99
1
0 1
1
0 1 0 75
201
end_operator
begin_operator
goto p11 p0
1
0 1
1
0 1 1 0
90
end_operator
begin_operator
goto p11 p12
1
0 1
1
0 1 1 2
8
end_operator
begin_operator
goto p11 p13
1
0 1
1
0 1 1 5
16
end_operator
begin_operator
goto p11 p14
1
0 1
1
0 1 1 6
25
end_operator
begin_operator
goto p11 p15
1
0 1
1
0 1 1 9
33
end_operator
begin_operator
goto p11 p16
1
0 1
1
0 1 1 11
41
end_operator
begin_operator
goto p11 p17
1
0 1
1
0 1 1 12
49
end_operator
begin_operator
goto p11 p18
1
0 1
1
0 1 1 15
57
end_operator
begin_operator
goto p11 p19
1
0 1
1
0 1 1 16
66
end_operator
begin_operator
goto p12 p0
1
0 1
1
0 1 2 0
98
end_operator
begin_operator
goto p12 p11
1
0 1
1
0 1 2 1
8
end_operator
begin_operator
goto p12 p13
1
0 1
1
0 1 2 5
8
end_operator
begin_operator
goto p12 p14
1
0 1
1
0 1 2 6
16
end_operator
begin_operator
goto p12 p15
1
0 1
1
0 1 2 9
25
end_operator
begin_operator
goto p12 p16
1
0 1
1
0 1 2 11
33
end_operator
begin_operator
goto p12 p17
1
0 1
1
0 1 2 12
41
end_operator
begin_operator
goto p12 p18
1
0 1
1
0 1 2 15
49
end_operator
begin_operator
goto p12 p19
1
0 1
1
0 1 2 16
57
end_operator
begin_operator
goto p123 p0
1
0 1
1
0 1 3 0
194
end_operator
begin_operator
goto p123 p124
1
0 1
1
0 1 3 4
8
end_operator
begin_operator
goto p123 p148
1
0 1
1
0 1 3 7
8
end_operator
begin_operator
goto p123 p149
1
0 1
1
0 1 3 8
12
end_operator
begin_operator
goto p123 p174
1
0 1
1
0 1 3 13
18
end_operator
begin_operator
goto p123 p73
1
0 1
1
0 1 3 72
16
end_operator
begin_operator
goto p123 p74
1
0 1
1
0 1 3 73
18
end_operator
begin_operator
goto p123 p98
1
0 1
1
0 1 3 74
8
end_operator
begin_operator
goto p123 p99
1
0 1
1
0 1 3 75
12
end_operator
begin_operator
goto p124 p0
1
0 1
1
0 1 4 0
202
end_operator
begin_operator
goto p124 p123
1
0 1
1
0 1 4 3
8
end_operator
begin_operator
goto p124 p148
1
0 1
1
0 1 4 7
12
end_operator
begin_operator
goto p124 p149
1
0 1
1
0 1 4 8
8
end_operator
begin_operator
goto p124 p174
1
0 1
1
0 1 4 13
16
end_operator
begin_operator
goto p124 p73
1
0 1
1
0 1 4 72
18
end_operator
begin_operator
goto p124 p74
1
0 1
1
0 1 4 73
16
end_operator
begin_operator
goto p124 p98
1
0 1
1
0 1 4 74
12
end_operator
begin_operator
goto p124 p99
1
0 1
1
0 1 4 75
8
end_operator
begin_operator
goto p13 p0
1
0 1
1
0 1 5 0
106
end_operator
begin_operator
goto p13 p11
1
0 1
1
0 1 5 1
16
end_operator
begin_operator
goto p13 p12
1
0 1
1
0 1 5 2
8
end_operator
begin_operator
goto p13 p14
1
0 1
1
0 1 5 6
8
end_operator
begin_operator
goto p13 p15
1
0 1
1
0 1 5 9
16
end_operator
begin_operator
goto p13 p16
1
0 1
1
0 1 5 11
25
end_operator
begin_operator
goto p13 p17
1
0 1
1
0 1 5 12
33
end_operator
begin_operator
goto p13 p18
1
0 1
1
0 1 5 15
41
end_operator
begin_operator
goto p13 p19
1
0 1
1
0 1 5 16
49
end_operator
begin_operator
goto p14 p0
1
0 1
1
0 1 6 0
115
end_operator
begin_operator
goto p14 p11
1
0 1
1
0 1 6 1
25
end_operator
begin_operator
goto p14 p12
1
0 1
1
0 1 6 2
16
end_operator
begin_operator
goto p14 p13
1
0 1
1
0 1 6 5
8
end_operator
begin_operator
goto p14 p15
1
0 1
1
0 1 6 9
8
end_operator
begin_operator
goto p14 p16
1
0 1
1
0 1 6 11
16
end_operator
begin_operator
goto p14 p17
1
0 1
1
0 1 6 12
25
end_operator
begin_operator
goto p14 p18
1
0 1
1
0 1 6 15
33
end_operator
begin_operator
goto p14 p19
1
0 1
1
0 1 6 16
41
end_operator
begin_operator
goto p148 p0
1
0 1
1
0 1 7 0
195
end_operator
begin_operator
goto p148 p123
1
0 1
1
0 1 7 3
8
end_operator
begin_operator
goto p148 p124
1
0 1
1
0 1 7 4
12
end_operator
begin_operator
goto p148 p149
1
0 1
1
0 1 7 8
8
end_operator
begin_operator
goto p148 p174
1
0 1
1
0 1 7 13
12
end_operator
begin_operator
goto p148 p199
1
0 1
1
0 1 7 17
18
end_operator
begin_operator
goto p148 p73
1
0 1
1
0 1 7 72
25
end_operator
begin_operator
goto p148 p98
1
0 1
1
0 1 7 74
16
end_operator
begin_operator
goto p148 p99
1
0 1
1
0 1 7 75
18
end_operator
begin_operator
goto p149 p0
1
0 1
1
0 1 8 0
203
end_operator
begin_operator
goto p149 p123
1
0 1
1
0 1 8 3
12
end_operator
begin_operator
goto p149 p124
1
0 1
1
0 1 8 4
8
end_operator
begin_operator
goto p149 p148
1
0 1
1
0 1 8 7
8
end_operator
begin_operator
goto p149 p174
1
0 1
1
0 1 8 13
8
end_operator
begin_operator
goto p149 p199
1
0 1
1
0 1 8 17
16
end_operator
begin_operator
goto p149 p224
1
0 1
1
0 1 8 22
25
end_operator
begin_operator
goto p149 p98
1
0 1
1
0 1 8 74
18
end_operator
begin_operator
goto p149 p99
1
0 1
1
0 1 8 75
16
end_operator
begin_operator
goto p15 p0
1
0 1
1
0 1 9 0
123
end_operator
begin_operator
goto p15 p11
1
0 1
1
0 1 9 1
33
end_operator
begin_operator
goto p15 p12
1
0 1
1
0 1 9 2
25
end_operator
begin_operator
goto p15 p13
1
0 1
1
0 1 9 5
16
end_operator
begin_operator
goto p15 p14
1
0 1
1
0 1 9 6
8
end_operator
begin_operator
goto p15 p16
1
0 1
1
0 1 9 11
8
end_operator
begin_operator
goto p15 p17
1
0 1
1
0 1 9 12
16
end_operator
begin_operator
goto p15 p18
1
0 1
1
0 1 9 15
25
end_operator
begin_operator
goto p15 p19
1
0 1
1
0 1 9 16
33
end_operator
begin_operator
goto p150 p0
1
0 1
1
0 1 10 0
49
end_operator
begin_operator
goto p150 p175
1
0 1
1
0 1 10 14
8
end_operator
begin_operator
goto p150 p200
1
0 1
1
0 1 10 19
16
end_operator
begin_operator
goto p150 p225
1
0 1
1
0 1 10 23
25
end_operator
begin_operator
goto p150 p250
1
0 1
1
0 1 10 27
33
end_operator
begin_operator
goto p150 p275
1
0 1
1
0 1 10 29
41
end_operator
begin_operator
goto p150 p300
1
0 1
1
0 1 10 32
49
end_operator
begin_operator
goto p150 p325
1
0 1
1
0 1 10 35
57
end_operator
begin_operator
goto p16 p0
1
0 1
1
0 1 11 0
131
end_operator
begin_operator
goto p16 p12
1
0 1
1
0 1 11 2
33
end_operator
begin_operator
goto p16 p13
1
0 1
1
0 1 11 5
25
end_operator
begin_operator
goto p16 p14
1
0 1
1
0 1 11 6
16
end_operator
begin_operator
goto p16 p15
1
0 1
1
0 1 11 9
8
end_operator
begin_operator
goto p16 p17
1
0 1
1
0 1 11 12
8
end_operator
begin_operator
goto p16 p18
1
0 1
1
0 1 11 15
16
end_operator
begin_operator
goto p16 p19
1
0 1
1
0 1 11 16
25
end_operator
begin_operator
goto p16 p20
1
0 1
1
0 1 11 18
33
end_operator
begin_operator
goto p17 p0
1
0 1
1
0 1 12 0
139
end_operator
begin_operator
goto p17 p13
1
0 1
1
0 1 12 5
33
end_operator
begin_operator
goto p17 p14
1
0 1
1
0 1 12 6
25
end_operator
begin_operator
goto p17 p15
1
0 1
1
0 1 12 9
16
end_operator
begin_operator
goto p17 p16
1
0 1
1
0 1 12 11
8
end_operator
begin_operator
goto p17 p18
1
0 1
1
0 1 12 15
8
end_operator
begin_operator
goto p17 p19
1
0 1
1
0 1 12 16
16
end_operator
begin_operator
goto p17 p20
1
0 1
1
0 1 12 18
25
end_operator
begin_operator
goto p17 p45
1
0 1
1
0 1 12 66
26
end_operator
begin_operator
goto p174 p0
1
0 1
1
0 1 13 0
205
end_operator
begin_operator
goto p174 p123
1
0 1
1
0 1 13 3
18
end_operator
begin_operator
goto p174 p124
1
0 1
1
0 1 13 4
16
end_operator
begin_operator
goto p174 p148
1
0 1
1
0 1 13 7
12
end_operator
begin_operator
goto p174 p149
1
0 1
1
0 1 13 8
8
end_operator
begin_operator
goto p174 p199
1
0 1
1
0 1 13 17
8
end_operator
begin_operator
goto p174 p224
1
0 1
1
0 1 13 22
16
end_operator
begin_operator
goto p174 p249
1
0 1
1
0 1 13 26
25
end_operator
begin_operator
goto p174 p99
1
0 1
1
0 1 13 75
25
end_operator
begin_operator
goto p175 p0
1
0 1
1
0 1 14 0
57
end_operator
begin_operator
goto p175 p150
1
0 1
1
0 1 14 10
8
end_operator
begin_operator
goto p175 p200
1
0 1
1
0 1 14 19
8
end_operator
begin_operator
goto p175 p225
1
0 1
1
0 1 14 23
16
end_operator
begin_operator
goto p175 p250
1
0 1
1
0 1 14 27
25
end_operator
begin_operator
goto p175 p275
1
0 1
1
0 1 14 29
33
end_operator
begin_operator
goto p175 p300
1
0 1
1
0 1 14 32
41
end_operator
begin_operator
goto p175 p325
1
0 1
1
0 1 14 35
49
end_operator
begin_operator
goto p18 p0
1
0 1
1
0 1 15 0
147
end_operator
begin_operator
goto p18 p15
1
0 1
1
0 1 15 9
25
end_operator
begin_operator
goto p18 p16
1
0 1
1
0 1 15 11
16
end_operator
begin_operator
goto p18 p17
1
0 1
1
0 1 15 12
8
end_operator
begin_operator
goto p18 p19
1
0 1
1
0 1 15 16
8
end_operator
begin_operator
goto p18 p20
1
0 1
1
0 1 15 18
16
end_operator
begin_operator
goto p18 p21
1
0 1
1
0 1 15 20
25
end_operator
begin_operator
goto p18 p45
1
0 1
1
0 1 15 66
18
end_operator
begin_operator
goto p18 p46
1
0 1
1
0 1 15 67
26
end_operator
begin_operator
goto p19 p0
1
0 1
1
0 1 16 0
156
end_operator
begin_operator
goto p19 p16
1
0 1
1
0 1 16 11
25
end_operator
begin_operator
goto p19 p17
1
0 1
1
0 1 16 12
16
end_operator
begin_operator
goto p19 p18
1
0 1
1
0 1 16 15
8
end_operator
begin_operator
goto p19 p20
1
0 1
1
0 1 16 18
8
end_operator
begin_operator
goto p19 p21
1
0 1
1
0 1 16 20
16
end_operator
begin_operator
goto p19 p22
1
0 1
1
0 1 16 21
25
end_operator
begin_operator
goto p19 p45
1
0 1
1
0 1 16 66
12
end_operator
begin_operator
goto p19 p46
1
0 1
1
0 1 16 67
18
end_operator
begin_operator
goto p199 p0
1
0 1
1
0 1 17 0
206
end_operator
begin_operator
goto p199 p123
1
0 1
1
0 1 17 3
26
end_operator
begin_operator
goto p199 p124
1
0 1
1
0 1 17 4
25
end_operator
begin_operator
goto p199 p148
1
0 1
1
0 1 17 7
18
end_operator
begin_operator
goto p199 p149
1
0 1
1
0 1 17 8
16
end_operator
begin_operator
goto p199 p174
1
0 1
1
0 1 17 13
8
end_operator
begin_operator
goto p199 p224
1
0 1
1
0 1 17 22
8
end_operator
begin_operator
goto p199 p249
1
0 1
1
0 1 17 26
16
end_operator
begin_operator
goto p199 p274
1
0 1
1
0 1 17 28
25
end_operator
begin_operator
goto p20 p0
1
0 1
1
0 1 18 0
164
end_operator
begin_operator
goto p20 p18
1
0 1
1
0 1 18 15
16
end_operator
begin_operator
goto p20 p19
1
0 1
1
0 1 18 16
8
end_operator
begin_operator
goto p20 p21
1
0 1
1
0 1 18 20
8
end_operator
begin_operator
goto p20 p22
1
0 1
1
0 1 18 21
16
end_operator
begin_operator
goto p20 p45
1
0 1
1
0 1 18 66
8
end_operator
begin_operator
goto p20 p46
1
0 1
1
0 1 18 67
12
end_operator
begin_operator
goto p20 p47
1
0 1
1
0 1 18 68
18
end_operator
begin_operator
goto p20 p72
1
0 1
1
0 1 18 71
23
end_operator
begin_operator
goto p200 p0
1
0 1
1
0 1 19 0
66
end_operator
begin_operator
goto p200 p150
1
0 1
1
0 1 19 10
16
end_operator
begin_operator
goto p200 p175
1
0 1
1
0 1 19 14
8
end_operator
begin_operator
goto p200 p225
1
0 1
1
0 1 19 23
8
end_operator
begin_operator
goto p200 p250
1
0 1
1
0 1 19 27
16
end_operator
begin_operator
goto p200 p275
1
0 1
1
0 1 19 29
25
end_operator
begin_operator
goto p200 p300
1
0 1
1
0 1 19 32
33
end_operator
begin_operator
goto p200 p325
1
0 1
1
0 1 19 35
41
end_operator
begin_operator
goto p200 p353
1
0 1
1
0 1 19 38
55
end_operator
begin_operator
goto p21 p0
1
0 1
1
0 1 20 0
172
end_operator
begin_operator
goto p21 p19
1
0 1
1
0 1 20 16
16
end_operator
begin_operator
goto p21 p20
1
0 1
1
0 1 20 18
8
end_operator
begin_operator
goto p21 p22
1
0 1
1
0 1 20 21
8
end_operator
begin_operator
goto p21 p23
1
0 1
1
0 1 20 24
16
end_operator
begin_operator
goto p21 p45
1
0 1
1
0 1 20 66
12
end_operator
begin_operator
goto p21 p46
1
0 1
1
0 1 20 67
8
end_operator
begin_operator
goto p21 p47
1
0 1
1
0 1 20 68
12
end_operator
begin_operator
goto p21 p72
1
0 1
1
0 1 20 71
18
end_operator
begin_operator
goto p22 p0
1
0 1
1
0 1 21 0
180
end_operator
begin_operator
goto p22 p20
1
0 1
1
0 1 21 18
16
end_operator
begin_operator
goto p22 p21
1
0 1
1
0 1 21 20
8
end_operator
begin_operator
goto p22 p23
1
0 1
1
0 1 21 24
8
end_operator
begin_operator
goto p22 p24
1
0 1
1
0 1 21 25
16
end_operator
begin_operator
goto p22 p46
1
0 1
1
0 1 21 67
12
end_operator
begin_operator
goto p22 p47
1
0 1
1
0 1 21 68
8
end_operator
begin_operator
goto p22 p48
1
0 1
1
0 1 21 69
12
end_operator
begin_operator
goto p22 p72
1
0 1
1
0 1 21 71
16
end_operator
begin_operator
goto p224 p0
1
0 1
1
0 1 22 0
207
end_operator
begin_operator
goto p224 p148
1
0 1
1
0 1 22 7
26
end_operator
begin_operator
goto p224 p149
1
0 1
1
0 1 22 8
25
end_operator
begin_operator
goto p224 p174
1
0 1
1
0 1 22 13
16
end_operator
begin_operator
goto p224 p199
1
0 1
1
0 1 22 17
8
end_operator
begin_operator
goto p224 p249
1
0 1
1
0 1 22 26
8
end_operator
begin_operator
goto p224 p274
1
0 1
1
0 1 22 28
16
end_operator
begin_operator
goto p224 p298
1
0 1
1
0 1 22 30
26
end_operator
begin_operator
goto p224 p299
1
0 1
1
0 1 22 31
25
end_operator
begin_operator
goto p225 p0
1
0 1
1
0 1 23 0
74
end_operator
begin_operator
goto p225 p150
1
0 1
1
0 1 23 10
25
end_operator
begin_operator
goto p225 p175
1
0 1
1
0 1 23 14
16
end_operator
begin_operator
goto p225 p200
1
0 1
1
0 1 23 19
8
end_operator
begin_operator
goto p225 p250
1
0 1
1
0 1 23 27
8
end_operator
begin_operator
goto p225 p275
1
0 1
1
0 1 23 29
16
end_operator
begin_operator
goto p225 p300
1
0 1
1
0 1 23 32
25
end_operator
begin_operator
goto p225 p325
1
0 1
1
0 1 23 35
33
end_operator
begin_operator
goto p225 p353
1
0 1
1
0 1 23 38
48
end_operator
begin_operator
goto p23 p0
1
0 1
1
0 1 24 0
188
end_operator
begin_operator
goto p23 p21
1
0 1
1
0 1 24 20
16
end_operator
begin_operator
goto p23 p22
1
0 1
1
0 1 24 21
8
end_operator
begin_operator
goto p23 p24
1
0 1
1
0 1 24 25
8
end_operator
begin_operator
goto p23 p47
1
0 1
1
0 1 24 68
12
end_operator
begin_operator
goto p23 p48
1
0 1
1
0 1 24 69
8
end_operator
begin_operator
goto p23 p49
1
0 1
1
0 1 24 70
12
end_operator
begin_operator
goto p23 p73
1
0 1
1
0 1 24 72
16
end_operator
begin_operator
goto p23 p74
1
0 1
1
0 1 24 73
18
end_operator
begin_operator
goto p24 p0
1
0 1
1
0 1 25 0
197
end_operator
begin_operator
goto p24 p22
1
0 1
1
0 1 25 21
16
end_operator
begin_operator
goto p24 p23
1
0 1
1
0 1 25 24
8
end_operator
begin_operator
goto p24 p47
1
0 1
1
0 1 25 68
18
end_operator
begin_operator
goto p24 p48
1
0 1
1
0 1 25 69
12
end_operator
begin_operator
goto p24 p49
1
0 1
1
0 1 25 70
8
end_operator
begin_operator
goto p24 p72
1
0 1
1
0 1 25 71
23
end_operator
begin_operator
goto p24 p73
1
0 1
1
0 1 25 72
18
end_operator
begin_operator
goto p24 p74
1
0 1
1
0 1 25 73
16
end_operator
begin_operator
goto p249 p0
1
0 1
1
0 1 26 0
210
end_operator
begin_operator
goto p249 p174
1
0 1
1
0 1 26 13
25
end_operator
begin_operator
goto p249 p199
1
0 1
1
0 1 26 17
16
end_operator
begin_operator
goto p249 p224
1
0 1
1
0 1 26 22
8
end_operator
begin_operator
goto p249 p274
1
0 1
1
0 1 26 28
8
end_operator
begin_operator
goto p249 p298
1
0 1
1
0 1 26 30
18
end_operator
begin_operator
goto p249 p299
1
0 1
1
0 1 26 31
16
end_operator
begin_operator
goto p249 p323
1
0 1
1
0 1 26 33
26
end_operator
begin_operator
goto p249 p324
1
0 1
1
0 1 26 34
25
end_operator
begin_operator
goto p250 p0
1
0 1
1
0 1 27 0
82
end_operator
begin_operator
goto p250 p150
1
0 1
1
0 1 27 10
33
end_operator
begin_operator
goto p250 p175
1
0 1
1
0 1 27 14
25
end_operator
begin_operator
goto p250 p200
1
0 1
1
0 1 27 19
16
end_operator
begin_operator
goto p250 p225
1
0 1
1
0 1 27 23
8
end_operator
begin_operator
goto p250 p275
1
0 1
1
0 1 27 29
8
end_operator
begin_operator
goto p250 p300
1
0 1
1
0 1 27 32
16
end_operator
begin_operator
goto p250 p325
1
0 1
1
0 1 27 35
25
end_operator
begin_operator
goto p250 p353
1
0 1
1
0 1 27 38
41
end_operator
begin_operator
goto p274 p0
1
0 1
1
0 1 28 0
214
end_operator
begin_operator
goto p274 p199
1
0 1
1
0 1 28 17
25
end_operator
begin_operator
goto p274 p224
1
0 1
1
0 1 28 22
16
end_operator
begin_operator
goto p274 p249
1
0 1
1
0 1 28 26
8
end_operator
begin_operator
goto p274 p298
1
0 1
1
0 1 28 30
12
end_operator
begin_operator
goto p274 p299
1
0 1
1
0 1 28 31
8
end_operator
begin_operator
goto p274 p323
1
0 1
1
0 1 28 33
18
end_operator
begin_operator
goto p274 p324
1
0 1
1
0 1 28 34
16
end_operator
begin_operator
goto p274 p349
1
0 1
1
0 1 28 37
25
end_operator
begin_operator
goto p275 p0
1
0 1
1
0 1 29 0
90
end_operator
begin_operator
goto p275 p150
1
0 1
1
0 1 29 10
41
end_operator
begin_operator
goto p275 p175
1
0 1
1
0 1 29 14
33
end_operator
begin_operator
goto p275 p200
1
0 1
1
0 1 29 19
25
end_operator
begin_operator
goto p275 p225
1
0 1
1
0 1 29 23
16
end_operator
begin_operator
goto p275 p250
1
0 1
1
0 1 29 27
8
end_operator
begin_operator
goto p275 p300
1
0 1
1
0 1 29 32
8
end_operator
begin_operator
goto p275 p325
1
0 1
1
0 1 29 35
16
end_operator
begin_operator
goto p275 p353
1
0 1
1
0 1 29 38
35
end_operator
begin_operator
goto p298 p0
1
0 1
1
0 1 30 0
209
end_operator
begin_operator
goto p298 p249
1
0 1
1
0 1 30 26
18
end_operator
begin_operator
goto p298 p274
1
0 1
1
0 1 30 28
12
end_operator
begin_operator
goto p298 p299
1
0 1
1
0 1 30 31
8
end_operator
begin_operator
goto p298 p323
1
0 1
1
0 1 30 33
8
end_operator
begin_operator
goto p298 p324
1
0 1
1
0 1 30 34
12
end_operator
begin_operator
goto p298 p348
1
0 1
1
0 1 30 36
16
end_operator
begin_operator
goto p298 p349
1
0 1
1
0 1 30 37
18
end_operator
begin_operator
goto p298 p373
1
0 1
1
0 1 30 40
25
end_operator
begin_operator
goto p299 p0
1
0 1
1
0 1 31 0
217
end_operator
begin_operator
goto p299 p224
1
0 1
1
0 1 31 22
25
end_operator
begin_operator
goto p299 p249
1
0 1
1
0 1 31 26
16
end_operator
begin_operator
goto p299 p274
1
0 1
1
0 1 31 28
8
end_operator
begin_operator
goto p299 p298
1
0 1
1
0 1 31 30
8
end_operator
begin_operator
goto p299 p323
1
0 1
1
0 1 31 33
12
end_operator
begin_operator
goto p299 p324
1
0 1
1
0 1 31 34
8
end_operator
begin_operator
goto p299 p348
1
0 1
1
0 1 31 36
18
end_operator
begin_operator
goto p299 p349
1
0 1
1
0 1 31 37
16
end_operator
begin_operator
goto p300 p0
1
0 1
1
0 1 32 0
98
end_operator
begin_operator
goto p300 p175
1
0 1
1
0 1 32 14
41
end_operator
begin_operator
goto p300 p200
1
0 1
1
0 1 32 19
33
end_operator
begin_operator
goto p300 p225
1
0 1
1
0 1 32 23
25
end_operator
begin_operator
goto p300 p250
1
0 1
1
0 1 32 27
16
end_operator
begin_operator
goto p300 p275
1
0 1
1
0 1 32 29
8
end_operator
begin_operator
goto p300 p325
1
0 1
1
0 1 32 35
8
end_operator
begin_operator
goto p300 p353
1
0 1
1
0 1 32 38
30
end_operator
begin_operator
goto p300 p380
1
0 1
1
0 1 32 42
48
end_operator
begin_operator
goto p323 p0
1
0 1
1
0 1 33 0
213
end_operator
begin_operator
goto p323 p274
1
0 1
1
0 1 33 28
18
end_operator
begin_operator
goto p323 p298
1
0 1
1
0 1 33 30
8
end_operator
begin_operator
goto p323 p299
1
0 1
1
0 1 33 31
12
end_operator
begin_operator
goto p323 p324
1
0 1
1
0 1 33 34
8
end_operator
begin_operator
goto p323 p348
1
0 1
1
0 1 33 36
8
end_operator
begin_operator
goto p323 p349
1
0 1
1
0 1 33 37
12
end_operator
begin_operator
goto p323 p373
1
0 1
1
0 1 33 40
16
end_operator
begin_operator
goto p323 p374
1
0 1
1
0 1 33 41
18
end_operator
begin_operator
goto p324 p0
1
0 1
1
0 1 34 0
220
end_operator
begin_operator
goto p324 p274
1
0 1
1
0 1 34 28
16
end_operator
begin_operator
goto p324 p298
1
0 1
1
0 1 34 30
12
end_operator
begin_operator
goto p324 p299
1
0 1
1
0 1 34 31
8
end_operator
begin_operator
goto p324 p323
1
0 1
1
0 1 34 33
8
end_operator
begin_operator
goto p324 p348
1
0 1
1
0 1 34 36
12
end_operator
begin_operator
goto p324 p349
1
0 1
1
0 1 34 37
8
end_operator
begin_operator
goto p324 p373
1
0 1
1
0 1 34 40
18
end_operator
begin_operator
goto p324 p374
1
0 1
1
0 1 34 41
16
end_operator
begin_operator
goto p325 p0
1
0 1
1
0 1 35 0
106
end_operator
begin_operator
goto p325 p175
1
0 1
1
0 1 35 14
49
end_operator
begin_operator
goto p325 p200
1
0 1
1
0 1 35 19
41
end_operator
begin_operator
goto p325 p225
1
0 1
1
0 1 35 23
33
end_operator
begin_operator
goto p325 p250
1
0 1
1
0 1 35 27
25
end_operator
begin_operator
goto p325 p275
1
0 1
1
0 1 35 29
16
end_operator
begin_operator
goto p325 p300
1
0 1
1
0 1 35 32
8
end_operator
begin_operator
goto p325 p353
1
0 1
1
0 1 35 38
26
end_operator
begin_operator
goto p325 p380
1
0 1
1
0 1 35 42
44
end_operator
begin_operator
goto p348 p0
1
0 1
1
0 1 36 0
218
end_operator
begin_operator
goto p348 p298
1
0 1
1
0 1 36 30
16
end_operator
begin_operator
goto p348 p323
1
0 1
1
0 1 36 33
8
end_operator
begin_operator
goto p348 p324
1
0 1
1
0 1 36 34
12
end_operator
begin_operator
goto p348 p349
1
0 1
1
0 1 36 37
8
end_operator
begin_operator
goto p348 p372
1
0 1
1
0 1 36 39
12
end_operator
begin_operator
goto p348 p373
1
0 1
1
0 1 36 40
8
end_operator
begin_operator
goto p348 p374
1
0 1
1
0 1 36 41
12
end_operator
begin_operator
goto p348 p398
1
0 1
1
0 1 36 46
16
end_operator
begin_operator
goto p349 p0
1
0 1
1
0 1 37 0
225
end_operator
begin_operator
goto p349 p299
1
0 1
1
0 1 37 31
16
end_operator
begin_operator
goto p349 p323
1
0 1
1
0 1 37 33
12
end_operator
begin_operator
goto p349 p324
1
0 1
1
0 1 37 34
8
end_operator
begin_operator
goto p349 p348
1
0 1
1
0 1 37 36
8
end_operator
begin_operator
goto p349 p372
1
0 1
1
0 1 37 39
18
end_operator
begin_operator
goto p349 p373
1
0 1
1
0 1 37 40
12
end_operator
begin_operator
goto p349 p374
1
0 1
1
0 1 37 41
8
end_operator
begin_operator
goto p349 p399
1
0 1
1
0 1 37 47
16
end_operator
begin_operator
goto p353 p0
1
0 1
1
0 1 38 0
119
end_operator
begin_operator
goto p353 p11
1
0 1
1
0 1 38 1
133
end_operator
begin_operator
goto p353 p12
1
0 1
1
0 1 38 2
138
end_operator
begin_operator
goto p353 p123
1
0 1
1
0 1 38 3
183
end_operator
begin_operator
goto p353 p124
1
0 1
1
0 1 38 4
191
end_operator
begin_operator
goto p353 p13
1
0 1
1
0 1 38 5
143
end_operator
begin_operator
goto p353 p14
1
0 1
1
0 1 38 6
148
end_operator
begin_operator
goto p353 p148
1
0 1
1
0 1 38 7
180
end_operator
begin_operator
goto p353 p149
1
0 1
1
0 1 38 8
188
end_operator
begin_operator
goto p353 p15
1
0 1
1
0 1 38 9
152
end_operator
begin_operator
goto p353 p150
1
0 1
1
0 1 38 10
70
end_operator
begin_operator
goto p353 p16
1
0 1
1
0 1 38 11
157
end_operator
begin_operator
goto p353 p17
1
0 1
1
0 1 38 12
162
end_operator
begin_operator
goto p353 p174
1
0 1
1
0 1 38 13
184
end_operator
begin_operator
goto p353 p175
1
0 1
1
0 1 38 14
63
end_operator
begin_operator
goto p353 p18
1
0 1
1
0 1 38 15
169
end_operator
begin_operator
goto p353 p19
1
0 1
1
0 1 38 16
176
end_operator
begin_operator
goto p353 p199
1
0 1
1
0 1 38 17
181
end_operator
begin_operator
goto p353 p20
1
0 1
1
0 1 38 18
182
end_operator
begin_operator
goto p353 p200
1
0 1
1
0 1 38 19
55
end_operator
begin_operator
goto p353 p21
1
0 1
1
0 1 38 20
189
end_operator
begin_operator
goto p353 p22
1
0 1
1
0 1 38 21
196
end_operator
begin_operator
goto p353 p224
1
0 1
1
0 1 38 22
180
end_operator
begin_operator
goto p353 p225
1
0 1
1
0 1 38 23
48
end_operator
begin_operator
goto p353 p23
1
0 1
1
0 1 38 24
203
end_operator
begin_operator
goto p353 p24
1
0 1
1
0 1 38 25
209
end_operator
begin_operator
goto p353 p249
1
0 1
1
0 1 38 26
179
end_operator
begin_operator
goto p353 p250
1
0 1
1
0 1 38 27
41
end_operator
begin_operator
goto p353 p274
1
0 1
1
0 1 38 28
177
end_operator
begin_operator
goto p353 p275
1
0 1
1
0 1 38 29
35
end_operator
begin_operator
goto p353 p298
1
0 1
1
0 1 38 30
168
end_operator
begin_operator
goto p353 p299
1
0 1
1
0 1 38 31
176
end_operator
begin_operator
goto p353 p300
1
0 1
1
0 1 38 32
30
end_operator
begin_operator
goto p353 p323
1
0 1
1
0 1 38 33
166
end_operator
begin_operator
goto p353 p324
1
0 1
1
0 1 38 34
175
end_operator
begin_operator
goto p353 p325
1
0 1
1
0 1 38 35
26
end_operator
begin_operator
goto p353 p348
1
0 1
1
0 1 38 36
165
end_operator
begin_operator
goto p353 p349
1
0 1
1
0 1 38 37
173
end_operator
begin_operator
goto p353 p372
1
0 1
1
0 1 38 39
156
end_operator
begin_operator
goto p353 p373
1
0 1
1
0 1 38 40
164
end_operator
begin_operator
goto p353 p374
1
0 1
1
0 1 38 41
172
end_operator
begin_operator
goto p353 p380
1
0 1
1
0 1 38 42
18
end_operator
begin_operator
goto p353 p395
1
0 1
1
0 1 38 43
141
end_operator
begin_operator
goto p353 p396
1
0 1
1
0 1 38 44
149
end_operator
begin_operator
goto p353 p397
1
0 1
1
0 1 38 45
157
end_operator
begin_operator
goto p353 p398
1
0 1
1
0 1 38 46
165
end_operator
begin_operator
goto p353 p399
1
0 1
1
0 1 38 47
173
end_operator
begin_operator
goto p353 p407
1
0 1
1
0 1 38 48
37
end_operator
begin_operator
goto p353 p408
1
0 1
1
0 1 38 49
44
end_operator
begin_operator
goto p353 p409
1
0 1
1
0 1 38 50
52
end_operator
begin_operator
goto p353 p410
1
0 1
1
0 1 38 51
60
end_operator
begin_operator
goto p353 p411
1
0 1
1
0 1 38 52
68
end_operator
begin_operator
goto p353 p412
1
0 1
1
0 1 38 53
76
end_operator
begin_operator
goto p353 p413
1
0 1
1
0 1 38 54
85
end_operator
begin_operator
goto p353 p414
1
0 1
1
0 1 38 55
93
end_operator
begin_operator
goto p353 p415
1
0 1
1
0 1 38 56
101
end_operator
begin_operator
goto p353 p416
1
0 1
1
0 1 38 57
109
end_operator
begin_operator
goto p353 p417
1
0 1
1
0 1 38 58
117
end_operator
begin_operator
goto p353 p418
1
0 1
1
0 1 38 59
126
end_operator
begin_operator
goto p353 p419
1
0 1
1
0 1 38 60
134
end_operator
begin_operator
goto p353 p420
1
0 1
1
0 1 38 61
142
end_operator
begin_operator
goto p353 p421
1
0 1
1
0 1 38 62
150
end_operator
begin_operator
goto p353 p422
1
0 1
1
0 1 38 63
158
end_operator
begin_operator
goto p353 p423
1
0 1
1
0 1 38 64
166
end_operator
begin_operator
goto p353 p424
1
0 1
1
0 1 38 65
175
end_operator
begin_operator
goto p353 p45
1
0 1
1
0 1 38 66
178
end_operator
begin_operator
goto p353 p46
1
0 1
1
0 1 38 67
184
end_operator
begin_operator
goto p353 p47
1
0 1
1
0 1 38 68
191
end_operator
begin_operator
goto p353 p48
1
0 1
1
0 1 38 69
198
end_operator
begin_operator
goto p353 p49
1
0 1
1
0 1 38 70
204
end_operator
begin_operator
goto p353 p72
1
0 1
1
0 1 38 71
186
end_operator
begin_operator
goto p353 p73
1
0 1
1
0 1 38 72
193
end_operator
begin_operator
goto p353 p74
1
0 1
1
0 1 38 73
200
end_operator
begin_operator
goto p353 p98
1
0 1
1
0 1 38 74
188
end_operator
begin_operator
goto p353 p99
1
0 1
1
0 1 38 75
195
end_operator
begin_operator
goto p372 p0
1
0 1
1
0 1 39 0
216
end_operator
begin_operator
goto p372 p348
1
0 1
1
0 1 39 36
12
end_operator
begin_operator
goto p372 p349
1
0 1
1
0 1 39 37
18
end_operator
begin_operator
goto p372 p373
1
0 1
1
0 1 39 40
8
end_operator
begin_operator
goto p372 p374
1
0 1
1
0 1 39 41
16
end_operator
begin_operator
goto p372 p396
1
0 1
1
0 1 39 44
12
end_operator
begin_operator
goto p372 p397
1
0 1
1
0 1 39 45
8
end_operator
begin_operator
goto p372 p398
1
0 1
1
0 1 39 46
12
end_operator
begin_operator
goto p372 p422
1
0 1
1
0 1 39 63
16
end_operator
begin_operator
goto p373 p0
1
0 1
1
0 1 40 0
223
end_operator
begin_operator
goto p373 p323
1
0 1
1
0 1 40 33
16
end_operator
begin_operator
goto p373 p348
1
0 1
1
0 1 40 36
8
end_operator
begin_operator
goto p373 p349
1
0 1
1
0 1 40 37
12
end_operator
begin_operator
goto p373 p372
1
0 1
1
0 1 40 39
8
end_operator
begin_operator
goto p373 p374
1
0 1
1
0 1 40 41
8
end_operator
begin_operator
goto p373 p397
1
0 1
1
0 1 40 45
12
end_operator
begin_operator
goto p373 p398
1
0 1
1
0 1 40 46
8
end_operator
begin_operator
goto p373 p399
1
0 1
1
0 1 40 47
12
end_operator
begin_operator
goto p374 p0
1
0 1
1
0 1 41 0
230
end_operator
begin_operator
goto p374 p324
1
0 1
1
0 1 41 34
16
end_operator
begin_operator
goto p374 p348
1
0 1
1
0 1 41 36
12
end_operator
begin_operator
goto p374 p349
1
0 1
1
0 1 41 37
8
end_operator
begin_operator
goto p374 p372
1
0 1
1
0 1 41 39
16
end_operator
begin_operator
goto p374 p373
1
0 1
1
0 1 41 40
8
end_operator
begin_operator
goto p374 p398
1
0 1
1
0 1 41 46
12
end_operator
begin_operator
goto p374 p399
1
0 1
1
0 1 41 47
8
end_operator
begin_operator
goto p374 p424
1
0 1
1
0 1 41 65
16
end_operator
begin_operator
goto p380 p0
1
0 1
1
0 1 42 0
130
end_operator
begin_operator
goto p380 p300
1
0 1
1
0 1 42 32
48
end_operator
begin_operator
goto p380 p325
1
0 1
1
0 1 42 35
44
end_operator
begin_operator
goto p380 p353
1
0 1
1
0 1 42 38
18
end_operator
begin_operator
goto p380 p407
1
0 1
1
0 1 42 48
18
end_operator
begin_operator
goto p380 p408
1
0 1
1
0 1 42 49
26
end_operator
begin_operator
goto p380 p409
1
0 1
1
0 1 42 50
34
end_operator
begin_operator
goto p380 p410
1
0 1
1
0 1 42 51
42
end_operator
begin_operator
goto p380 p411
1
0 1
1
0 1 42 52
50
end_operator
begin_operator
goto p395 p0
1
0 1
1
0 1 43 0
207
end_operator
begin_operator
goto p395 p372
1
0 1
1
0 1 43 39
18
end_operator
begin_operator
goto p395 p396
1
0 1
1
0 1 43 44
8
end_operator
begin_operator
goto p395 p397
1
0 1
1
0 1 43 45
16
end_operator
begin_operator
goto p395 p418
1
0 1
1
0 1 43 59
18
end_operator
begin_operator
goto p395 p419
1
0 1
1
0 1 43 60
12
end_operator
begin_operator
goto p395 p420
1
0 1
1
0 1 43 61
8
end_operator
begin_operator
goto p395 p421
1
0 1
1
0 1 43 62
12
end_operator
begin_operator
goto p395 p422
1
0 1
1
0 1 43 63
18
end_operator
begin_operator
goto p396 p0
1
0 1
1
0 1 44 0
214
end_operator
begin_operator
goto p396 p372
1
0 1
1
0 1 44 39
12
end_operator
begin_operator
goto p396 p373
1
0 1
1
0 1 44 40
18
end_operator
begin_operator
goto p396 p395
1
0 1
1
0 1 44 43
8
end_operator
begin_operator
goto p396 p397
1
0 1
1
0 1 44 45
8
end_operator
begin_operator
goto p396 p398
1
0 1
1
0 1 44 46
16
end_operator
begin_operator
goto p396 p420
1
0 1
1
0 1 44 61
12
end_operator
begin_operator
goto p396 p421
1
0 1
1
0 1 44 62
8
end_operator
begin_operator
goto p396 p422
1
0 1
1
0 1 44 63
12
end_operator
begin_operator
goto p397 p0
1
0 1
1
0 1 45 0
221
end_operator
begin_operator
goto p397 p372
1
0 1
1
0 1 45 39
8
end_operator
begin_operator
goto p397 p373
1
0 1
1
0 1 45 40
12
end_operator
begin_operator
goto p397 p395
1
0 1
1
0 1 45 43
16
end_operator
begin_operator
goto p397 p396
1
0 1
1
0 1 45 44
8
end_operator
begin_operator
goto p397 p398
1
0 1
1
0 1 45 46
8
end_operator
begin_operator
goto p397 p421
1
0 1
1
0 1 45 62
12
end_operator
begin_operator
goto p397 p422
1
0 1
1
0 1 45 63
8
end_operator
begin_operator
goto p397 p423
1
0 1
1
0 1 45 64
12
end_operator
begin_operator
goto p398 p0
1
0 1
1
0 1 46 0
228
end_operator
begin_operator
goto p398 p372
1
0 1
1
0 1 46 39
12
end_operator
begin_operator
goto p398 p373
1
0 1
1
0 1 46 40
8
end_operator
begin_operator
goto p398 p374
1
0 1
1
0 1 46 41
12
end_operator
begin_operator
goto p398 p397
1
0 1
1
0 1 46 45
8
end_operator
begin_operator
goto p398 p399
1
0 1
1
0 1 46 47
8
end_operator
begin_operator
goto p398 p422
1
0 1
1
0 1 46 63
12
end_operator
begin_operator
goto p398 p423
1
0 1
1
0 1 46 64
8
end_operator
begin_operator
goto p398 p424
1
0 1
1
0 1 46 65
12
end_operator
begin_operator
goto p399 p0
1
0 1
1
0 1 47 0
234
end_operator
begin_operator
goto p399 p349
1
0 1
1
0 1 47 37
16
end_operator
begin_operator
goto p399 p373
1
0 1
1
0 1 47 40
12
end_operator
begin_operator
goto p399 p374
1
0 1
1
0 1 47 41
8
end_operator
begin_operator
goto p399 p397
1
0 1
1
0 1 47 45
16
end_operator
begin_operator
goto p399 p398
1
0 1
1
0 1 47 46
8
end_operator
begin_operator
goto p399 p422
1
0 1
1
0 1 47 63
18
end_operator
begin_operator
goto p399 p423
1
0 1
1
0 1 47 64
12
end_operator
begin_operator
goto p399 p424
1
0 1
1
0 1 47 65
8
end_operator
begin_operator
goto p407 p0
1
0 1
1
0 1 48 0
143
end_operator
begin_operator
goto p407 p353
1
0 1
1
0 1 48 38
37
end_operator
begin_operator
goto p407 p380
1
0 1
1
0 1 48 42
18
end_operator
begin_operator
goto p407 p408
1
0 1
1
0 1 48 49
8
end_operator
begin_operator
goto p407 p409
1
0 1
1
0 1 48 50
16
end_operator
begin_operator
goto p407 p410
1
0 1
1
0 1 48 51
25
end_operator
begin_operator
goto p407 p411
1
0 1
1
0 1 48 52
33
end_operator
begin_operator
goto p407 p412
1
0 1
1
0 1 48 53
41
end_operator
begin_operator
goto p407 p413
1
0 1
1
0 1 48 54
49
end_operator
begin_operator
goto p408 p0
1
0 1
1
0 1 49 0
147
end_operator
begin_operator
goto p408 p353
1
0 1
1
0 1 49 38
44
end_operator
begin_operator
goto p408 p380
1
0 1
1
0 1 49 42
26
end_operator
begin_operator
goto p408 p407
1
0 1
1
0 1 49 48
8
end_operator
begin_operator
goto p408 p409
1
0 1
1
0 1 49 50
8
end_operator
begin_operator
goto p408 p410
1
0 1
1
0 1 49 51
16
end_operator
begin_operator
goto p408 p411
1
0 1
1
0 1 49 52
25
end_operator
begin_operator
goto p408 p412
1
0 1
1
0 1 49 53
33
end_operator
begin_operator
goto p408 p413
1
0 1
1
0 1 49 54
41
end_operator
begin_operator
goto p409 p0
1
0 1
1
0 1 50 0
151
end_operator
begin_operator
goto p409 p380
1
0 1
1
0 1 50 42
34
end_operator
begin_operator
goto p409 p407
1
0 1
1
0 1 50 48
16
end_operator
begin_operator
goto p409 p408
1
0 1
1
0 1 50 49
8
end_operator
begin_operator
goto p409 p410
1
0 1
1
0 1 50 51
8
end_operator
begin_operator
goto p409 p411
1
0 1
1
0 1 50 52
16
end_operator
begin_operator
goto p409 p412
1
0 1
1
0 1 50 53
25
end_operator
begin_operator
goto p409 p413
1
0 1
1
0 1 50 54
33
end_operator
begin_operator
goto p409 p414
1
0 1
1
0 1 50 55
41
end_operator
begin_operator
goto p410 p0
1
0 1
1
0 1 51 0
156
end_operator
begin_operator
goto p410 p407
1
0 1
1
0 1 51 48
25
end_operator
begin_operator
goto p410 p408
1
0 1
1
0 1 51 49
16
end_operator
begin_operator
goto p410 p409
1
0 1
1
0 1 51 50
8
end_operator
begin_operator
goto p410 p411
1
0 1
1
0 1 51 52
8
end_operator
begin_operator
goto p410 p412
1
0 1
1
0 1 51 53
16
end_operator
begin_operator
goto p410 p413
1
0 1
1
0 1 51 54
25
end_operator
begin_operator
goto p410 p414
1
0 1
1
0 1 51 55
33
end_operator
begin_operator
goto p410 p415
1
0 1
1
0 1 51 56
41
end_operator
begin_operator
goto p411 p0
1
0 1
1
0 1 52 0
161
end_operator
begin_operator
goto p411 p407
1
0 1
1
0 1 52 48
33
end_operator
begin_operator
goto p411 p408
1
0 1
1
0 1 52 49
25
end_operator
begin_operator
goto p411 p409
1
0 1
1
0 1 52 50
16
end_operator
begin_operator
goto p411 p410
1
0 1
1
0 1 52 51
8
end_operator
begin_operator
goto p411 p412
1
0 1
1
0 1 52 53
8
end_operator
begin_operator
goto p411 p413
1
0 1
1
0 1 52 54
16
end_operator
begin_operator
goto p411 p414
1
0 1
1
0 1 52 55
25
end_operator
begin_operator
goto p411 p415
1
0 1
1
0 1 52 56
33
end_operator
begin_operator
goto p412 p0
1
0 1
1
0 1 53 0
166
end_operator
begin_operator
goto p412 p408
1
0 1
1
0 1 53 49
33
end_operator
begin_operator
goto p412 p409
1
0 1
1
0 1 53 50
25
end_operator
begin_operator
goto p412 p410
1
0 1
1
0 1 53 51
16
end_operator
begin_operator
goto p412 p411
1
0 1
1
0 1 53 52
8
end_operator
begin_operator
goto p412 p413
1
0 1
1
0 1 53 54
8
end_operator
begin_operator
goto p412 p414
1
0 1
1
0 1 53 55
16
end_operator
begin_operator
goto p412 p415
1
0 1
1
0 1 53 56
25
end_operator
begin_operator
goto p412 p416
1
0 1
1
0 1 53 57
33
end_operator
begin_operator
goto p413 p0
1
0 1
1
0 1 54 0
171
end_operator
begin_operator
goto p413 p409
1
0 1
1
0 1 54 50
33
end_operator
begin_operator
goto p413 p410
1
0 1
1
0 1 54 51
25
end_operator
begin_operator
goto p413 p411
1
0 1
1
0 1 54 52
16
end_operator
begin_operator
goto p413 p412
1
0 1
1
0 1 54 53
8
end_operator
begin_operator
goto p413 p414
1
0 1
1
0 1 54 55
8
end_operator
begin_operator
goto p413 p415
1
0 1
1
0 1 54 56
16
end_operator
begin_operator
goto p413 p416
1
0 1
1
0 1 54 57
25
end_operator
begin_operator
goto p413 p417
1
0 1
1
0 1 54 58
33
end_operator
begin_operator
goto p414 p0
1
0 1
1
0 1 55 0
176
end_operator
begin_operator
goto p414 p410
1
0 1
1
0 1 55 51
33
end_operator
begin_operator
goto p414 p411
1
0 1
1
0 1 55 52
25
end_operator
begin_operator
goto p414 p412
1
0 1
1
0 1 55 53
16
end_operator
begin_operator
goto p414 p413
1
0 1
1
0 1 55 54
8
end_operator
begin_operator
goto p414 p415
1
0 1
1
0 1 55 56
8
end_operator
begin_operator
goto p414 p416
1
0 1
1
0 1 55 57
16
end_operator
begin_operator
goto p414 p417
1
0 1
1
0 1 55 58
25
end_operator
begin_operator
goto p414 p418
1
0 1
1
0 1 55 59
33
end_operator
begin_operator
goto p415 p0
1
0 1
1
0 1 56 0
180
end_operator
begin_operator
goto p415 p411
1
0 1
1
0 1 56 52
33
end_operator
begin_operator
goto p415 p412
1
0 1
1
0 1 56 53
25
end_operator
begin_operator
goto p415 p413
1
0 1
1
0 1 56 54
16
end_operator
begin_operator
goto p415 p414
1
0 1
1
0 1 56 55
8
end_operator
begin_operator
goto p415 p416
1
0 1
1
0 1 56 57
8
end_operator
begin_operator
goto p415 p417
1
0 1
1
0 1 56 58
16
end_operator
begin_operator
goto p415 p418
1
0 1
1
0 1 56 59
25
end_operator
begin_operator
goto p415 p419
1
0 1
1
0 1 56 60
33
end_operator
begin_operator
goto p416 p0
1
0 1
1
0 1 57 0
185
end_operator
begin_operator
goto p416 p412
1
0 1
1
0 1 57 53
33
end_operator
begin_operator
goto p416 p413
1
0 1
1
0 1 57 54
25
end_operator
begin_operator
goto p416 p414
1
0 1
1
0 1 57 55
16
end_operator
begin_operator
goto p416 p415
1
0 1
1
0 1 57 56
8
end_operator
begin_operator
goto p416 p417
1
0 1
1
0 1 57 58
8
end_operator
begin_operator
goto p416 p418
1
0 1
1
0 1 57 59
16
end_operator
begin_operator
goto p416 p419
1
0 1
1
0 1 57 60
25
end_operator
begin_operator
goto p416 p420
1
0 1
1
0 1 57 61
33
end_operator
begin_operator
goto p417 p0
1
0 1
1
0 1 58 0
192
end_operator
begin_operator
goto p417 p395
1
0 1
1
0 1 58 43
26
end_operator
begin_operator
goto p417 p413
1
0 1
1
0 1 58 54
33
end_operator
begin_operator
goto p417 p414
1
0 1
1
0 1 58 55
25
end_operator
begin_operator
goto p417 p415
1
0 1
1
0 1 58 56
16
end_operator
begin_operator
goto p417 p416
1
0 1
1
0 1 58 57
8
end_operator
begin_operator
goto p417 p418
1
0 1
1
0 1 58 59
8
end_operator
begin_operator
goto p417 p419
1
0 1
1
0 1 58 60
16
end_operator
begin_operator
goto p417 p420
1
0 1
1
0 1 58 61
25
end_operator
begin_operator
goto p418 p0
1
0 1
1
0 1 59 0
199
end_operator
begin_operator
goto p418 p395
1
0 1
1
0 1 59 43
18
end_operator
begin_operator
goto p418 p396
1
0 1
1
0 1 59 44
26
end_operator
begin_operator
goto p418 p415
1
0 1
1
0 1 59 56
25
end_operator
begin_operator
goto p418 p416
1
0 1
1
0 1 59 57
16
end_operator
begin_operator
goto p418 p417
1
0 1
1
0 1 59 58
8
end_operator
begin_operator
goto p418 p419
1
0 1
1
0 1 59 60
8
end_operator
begin_operator
goto p418 p420
1
0 1
1
0 1 59 61
16
end_operator
begin_operator
goto p418 p421
1
0 1
1
0 1 59 62
25
end_operator
begin_operator
goto p419 p0
1
0 1
1
0 1 60 0
206
end_operator
begin_operator
goto p419 p395
1
0 1
1
0 1 60 43
12
end_operator
begin_operator
goto p419 p396
1
0 1
1
0 1 60 44
18
end_operator
begin_operator
goto p419 p416
1
0 1
1
0 1 60 57
25
end_operator
begin_operator
goto p419 p417
1
0 1
1
0 1 60 58
16
end_operator
begin_operator
goto p419 p418
1
0 1
1
0 1 60 59
8
end_operator
begin_operator
goto p419 p420
1
0 1
1
0 1 60 61
8
end_operator
begin_operator
goto p419 p421
1
0 1
1
0 1 60 62
16
end_operator
begin_operator
goto p419 p422
1
0 1
1
0 1 60 63
25
end_operator
begin_operator
goto p420 p0
1
0 1
1
0 1 61 0
212
end_operator
begin_operator
goto p420 p372
1
0 1
1
0 1 61 39
23
end_operator
begin_operator
goto p420 p395
1
0 1
1
0 1 61 43
8
end_operator
begin_operator
goto p420 p396
1
0 1
1
0 1 61 44
12
end_operator
begin_operator
goto p420 p397
1
0 1
1
0 1 61 45
18
end_operator
begin_operator
goto p420 p418
1
0 1
1
0 1 61 59
16
end_operator
begin_operator
goto p420 p419
1
0 1
1
0 1 61 60
8
end_operator
begin_operator
goto p420 p421
1
0 1
1
0 1 61 62
8
end_operator
begin_operator
goto p420 p422
1
0 1
1
0 1 61 63
16
end_operator
begin_operator
goto p421 p0
1
0 1
1
0 1 62 0
219
end_operator
begin_operator
goto p421 p372
1
0 1
1
0 1 62 39
18
end_operator
begin_operator
goto p421 p395
1
0 1
1
0 1 62 43
12
end_operator
begin_operator
goto p421 p396
1
0 1
1
0 1 62 44
8
end_operator
begin_operator
goto p421 p397
1
0 1
1
0 1 62 45
12
end_operator
begin_operator
goto p421 p419
1
0 1
1
0 1 62 60
16
end_operator
begin_operator
goto p421 p420
1
0 1
1
0 1 62 61
8
end_operator
begin_operator
goto p421 p422
1
0 1
1
0 1 62 63
8
end_operator
begin_operator
goto p421 p423
1
0 1
1
0 1 62 64
16
end_operator
begin_operator
goto p422 p0
1
0 1
1
0 1 63 0
226
end_operator
begin_operator
goto p422 p372
1
0 1
1
0 1 63 39
16
end_operator
begin_operator
goto p422 p396
1
0 1
1
0 1 63 44
12
end_operator
begin_operator
goto p422 p397
1
0 1
1
0 1 63 45
8
end_operator
begin_operator
goto p422 p398
1
0 1
1
0 1 63 46
12
end_operator
begin_operator
goto p422 p420
1
0 1
1
0 1 63 61
16
end_operator
begin_operator
goto p422 p421
1
0 1
1
0 1 63 62
8
end_operator
begin_operator
goto p422 p423
1
0 1
1
0 1 63 64
8
end_operator
begin_operator
goto p422 p424
1
0 1
1
0 1 63 65
16
end_operator
begin_operator
goto p423 p0
1
0 1
1
0 1 64 0
232
end_operator
begin_operator
goto p423 p373
1
0 1
1
0 1 64 40
16
end_operator
begin_operator
goto p423 p374
1
0 1
1
0 1 64 41
18
end_operator
begin_operator
goto p423 p397
1
0 1
1
0 1 64 45
12
end_operator
begin_operator
goto p423 p398
1
0 1
1
0 1 64 46
8
end_operator
begin_operator
goto p423 p399
1
0 1
1
0 1 64 47
12
end_operator
begin_operator
goto p423 p421
1
0 1
1
0 1 64 62
16
end_operator
begin_operator
goto p423 p422
1
0 1
1
0 1 64 63
8
end_operator
begin_operator
goto p423 p424
1
0 1
1
0 1 64 65
8
end_operator
begin_operator
goto p424 p0
1
0 1
1
0 1 65 0
239
end_operator
begin_operator
goto p424 p372
1
0 1
1
0 1 65 39
23
end_operator
begin_operator
goto p424 p373
1
0 1
1
0 1 65 40
18
end_operator
begin_operator
goto p424 p374
1
0 1
1
0 1 65 41
16
end_operator
begin_operator
goto p424 p397
1
0 1
1
0 1 65 45
18
end_operator
begin_operator
goto p424 p398
1
0 1
1
0 1 65 46
12
end_operator
begin_operator
goto p424 p399
1
0 1
1
0 1 65 47
8
end_operator
begin_operator
goto p424 p422
1
0 1
1
0 1 65 63
16
end_operator
begin_operator
goto p424 p423
1
0 1
1
0 1 65 64
8
end_operator
begin_operator
goto p45 p0
1
0 1
1
0 1 66 0
165
end_operator
begin_operator
goto p45 p18
1
0 1
1
0 1 66 15
18
end_operator
begin_operator
goto p45 p19
1
0 1
1
0 1 66 16
12
end_operator
begin_operator
goto p45 p20
1
0 1
1
0 1 66 18
8
end_operator
begin_operator
goto p45 p21
1
0 1
1
0 1 66 20
12
end_operator
begin_operator
goto p45 p22
1
0 1
1
0 1 66 21
18
end_operator
begin_operator
goto p45 p46
1
0 1
1
0 1 66 67
8
end_operator
begin_operator
goto p45 p47
1
0 1
1
0 1 66 68
16
end_operator
begin_operator
goto p45 p72
1
0 1
1
0 1 66 71
18
end_operator
begin_operator
goto p46 p0
1
0 1
1
0 1 67 0
173
end_operator
begin_operator
goto p46 p20
1
0 1
1
0 1 67 18
12
end_operator
begin_operator
goto p46 p21
1
0 1
1
0 1 67 20
8
end_operator
begin_operator
goto p46 p22
1
0 1
1
0 1 67 21
12
end_operator
begin_operator
goto p46 p45
1
0 1
1
0 1 67 66
8
end_operator
begin_operator
goto p46 p47
1
0 1
1
0 1 67 68
8
end_operator
begin_operator
goto p46 p48
1
0 1
1
0 1 67 69
16
end_operator
begin_operator
goto p46 p72
1
0 1
1
0 1 67 71
12
end_operator
begin_operator
goto p46 p73
1
0 1
1
0 1 67 72
18
end_operator
begin_operator
goto p47 p0
1
0 1
1
0 1 68 0
182
end_operator
begin_operator
goto p47 p21
1
0 1
1
0 1 68 20
12
end_operator
begin_operator
goto p47 p22
1
0 1
1
0 1 68 21
8
end_operator
begin_operator
goto p47 p23
1
0 1
1
0 1 68 24
12
end_operator
begin_operator
goto p47 p45
1
0 1
1
0 1 68 66
16
end_operator
begin_operator
goto p47 p46
1
0 1
1
0 1 68 67
8
end_operator
begin_operator
goto p47 p48
1
0 1
1
0 1 68 69
8
end_operator
begin_operator
goto p47 p72
1
0 1
1
0 1 68 71
8
end_operator
begin_operator
goto p47 p73
1
0 1
1
0 1 68 72
12
end_operator
begin_operator
goto p48 p0
1
0 1
1
0 1 69 0
190
end_operator
begin_operator
goto p48 p22
1
0 1
1
0 1 69 21
12
end_operator
begin_operator
goto p48 p23
1
0 1
1
0 1 69 24
8
end_operator
begin_operator
goto p48 p24
1
0 1
1
0 1 69 25
12
end_operator
begin_operator
goto p48 p47
1
0 1
1
0 1 69 68
8
end_operator
begin_operator
goto p48 p49
1
0 1
1
0 1 69 70
8
end_operator
begin_operator
goto p48 p72
1
0 1
1
0 1 69 71
12
end_operator
begin_operator
goto p48 p73
1
0 1
1
0 1 69 72
8
end_operator
begin_operator
goto p48 p74
1
0 1
1
0 1 69 73
12
end_operator
begin_operator
goto p49 p0
1
0 1
1
0 1 70 0
198
end_operator
begin_operator
goto p49 p22
1
0 1
1
0 1 70 21
18
end_operator
begin_operator
goto p49 p23
1
0 1
1
0 1 70 24
12
end_operator
begin_operator
goto p49 p24
1
0 1
1
0 1 70 25
8
end_operator
begin_operator
goto p49 p47
1
0 1
1
0 1 70 68
16
end_operator
begin_operator
goto p49 p48
1
0 1
1
0 1 70 69
8
end_operator
begin_operator
goto p49 p73
1
0 1
1
0 1 70 72
12
end_operator
begin_operator
goto p49 p74
1
0 1
1
0 1 70 73
8
end_operator
begin_operator
goto p49 p99
1
0 1
1
0 1 70 75
16
end_operator
begin_operator
goto p72 p0
1
0 1
1
0 1 71 0
183
end_operator
begin_operator
goto p72 p21
1
0 1
1
0 1 71 20
18
end_operator
begin_operator
goto p72 p22
1
0 1
1
0 1 71 21
16
end_operator
begin_operator
goto p72 p46
1
0 1
1
0 1 71 67
12
end_operator
begin_operator
goto p72 p47
1
0 1
1
0 1 71 68
8
end_operator
begin_operator
goto p72 p48
1
0 1
1
0 1 71 69
12
end_operator
begin_operator
goto p72 p73
1
0 1
1
0 1 71 72
8
end_operator
begin_operator
goto p72 p74
1
0 1
1
0 1 71 73
16
end_operator
begin_operator
goto p72 p98
1
0 1
1
0 1 71 74
12
end_operator
begin_operator
goto p73 p0
1
0 1
1
0 1 72 0
191
end_operator
begin_operator
goto p73 p123
1
0 1
1
0 1 72 3
16
end_operator
begin_operator
goto p73 p47
1
0 1
1
0 1 72 68
12
end_operator
begin_operator
goto p73 p48
1
0 1
1
0 1 72 69
8
end_operator
begin_operator
goto p73 p49
1
0 1
1
0 1 72 70
12
end_operator
begin_operator
goto p73 p72
1
0 1
1
0 1 72 71
8
end_operator
begin_operator
goto p73 p74
1
0 1
1
0 1 72 73
8
end_operator
begin_operator
goto p73 p98
1
0 1
1
0 1 72 74
8
end_operator
begin_operator
goto p73 p99
1
0 1
1
0 1 72 75
12
end_operator
begin_operator
goto p74 p0
1
0 1
1
0 1 73 0
199
end_operator
begin_operator
goto p74 p124
1
0 1
1
0 1 73 4
16
end_operator
begin_operator
goto p74 p24
1
0 1
1
0 1 73 25
16
end_operator
begin_operator
goto p74 p48
1
0 1
1
0 1 73 69
12
end_operator
begin_operator
goto p74 p49
1
0 1
1
0 1 73 70
8
end_operator
begin_operator
goto p74 p72
1
0 1
1
0 1 73 71
16
end_operator
begin_operator
goto p74 p73
1
0 1
1
0 1 73 72
8
end_operator
begin_operator
goto p74 p98
1
0 1
1
0 1 73 74
12
end_operator
begin_operator
goto p74 p99
1
0 1
1
0 1 73 75
8
end_operator
begin_operator
goto p98 p0
1
0 1
1
0 1 74 0
192
end_operator
begin_operator
goto p98 p123
1
0 1
1
0 1 74 3
8
end_operator
begin_operator
goto p98 p124
1
0 1
1
0 1 74 4
12
end_operator
begin_operator
goto p98 p148
1
0 1
1
0 1 74 7
16
end_operator
begin_operator
goto p98 p48
1
0 1
1
0 1 74 69
16
end_operator
begin_operator
goto p98 p72
1
0 1
1
0 1 74 71
12
end_operator
begin_operator
goto p98 p73
1
0 1
1
0 1 74 72
8
end_operator
begin_operator
goto p98 p74
1
0 1
1
0 1 74 73
12
end_operator
begin_operator
goto p98 p99
1
0 1
1
0 1 74 75
8
end_operator
begin_operator
goto p99 p0
1
0 1
1
0 1 75 0
201
end_operator
begin_operator
goto p99 p123
1
0 1
1
0 1 75 3
12
end_operator
begin_operator
goto p99 p124
1
0 1
1
0 1 75 4
8
end_operator
begin_operator
goto p99 p149
1
0 1
1
0 1 75 8
16
end_operator
begin_operator
goto p99 p49
1
0 1
1
0 1 75 70
16
end_operator
begin_operator
goto p99 p72
1
0 1
1
0 1 75 71
18
end_operator
begin_operator
goto p99 p73
1
0 1
1
0 1 75 72
12
end_operator
begin_operator
goto p99 p74
1
0 1
1
0 1 75 73
8
end_operator
begin_operator
goto p99 p98
1
0 1
1
0 1 75 74
8
end_operator
begin_operator
observe p11
2
1 1
0 1
1
0 2 -1 0
55
end_operator
begin_operator
observe p12
2
1 2
0 1
1
0 4 -1 0
55
end_operator
begin_operator
observe p123
2
1 3
0 1
1
0 6 -1 0
55
end_operator
begin_operator
observe p124
2
1 4
0 1
1
0 8 -1 0
55
end_operator
begin_operator
observe p13
2
1 5
0 1
1
0 10 -1 0
55
end_operator
begin_operator
observe p14
2
1 6
0 1
1
0 12 -1 0
55
end_operator
begin_operator
observe p148
2
1 7
0 1
1
0 14 -1 0
55
end_operator
begin_operator
observe p149
2
1 8
0 1
1
0 16 -1 0
55
end_operator
begin_operator
observe p15
2
1 9
0 1
1
0 18 -1 0
55
end_operator
begin_operator
observe p150
2
1 10
0 1
1
0 20 -1 0
55
end_operator
begin_operator
observe p16
2
1 11
0 1
1
0 22 -1 0
55
end_operator
begin_operator
observe p17
2
1 12
0 1
1
0 24 -1 0
55
end_operator
begin_operator
observe p174
2
1 13
0 1
1
0 26 -1 0
55
end_operator
begin_operator
observe p175
2
1 14
0 1
1
0 28 -1 0
55
end_operator
begin_operator
observe p18
2
1 15
0 1
1
0 30 -1 0
55
end_operator
begin_operator
observe p19
2
1 16
0 1
1
0 32 -1 0
55
end_operator
begin_operator
observe p199
2
1 17
0 1
1
0 34 -1 0
55
end_operator
begin_operator
observe p20
2
1 18
0 1
1
0 36 -1 0
55
end_operator
begin_operator
observe p200
2
1 19
0 1
1
0 38 -1 0
55
end_operator
begin_operator
observe p21
2
1 20
0 1
1
0 40 -1 0
55
end_operator
begin_operator
observe p22
2
1 21
0 1
1
0 42 -1 0
55
end_operator
begin_operator
observe p224
2
1 22
0 1
1
0 44 -1 0
55
end_operator
begin_operator
observe p225
2
1 23
0 1
1
0 46 -1 0
55
end_operator
begin_operator
observe p23
2
1 24
0 1
1
0 48 -1 0
55
end_operator
begin_operator
observe p24
2
1 25
0 1
1
0 50 -1 0
55
end_operator
begin_operator
observe p249
2
1 26
0 1
1
0 52 -1 0
55
end_operator
begin_operator
observe p250
2
1 27
0 1
1
0 54 -1 0
55
end_operator
begin_operator
observe p274
2
1 28
0 1
1
0 56 -1 0
55
end_operator
begin_operator
observe p275
2
1 29
0 1
1
0 58 -1 0
55
end_operator
begin_operator
observe p298
2
1 30
0 1
1
0 60 -1 0
55
end_operator
begin_operator
observe p299
2
1 31
0 1
1
0 62 -1 0
55
end_operator
begin_operator
observe p300
2
1 32
0 1
1
0 64 -1 0
55
end_operator
begin_operator
observe p323
2
1 33
0 1
1
0 66 -1 0
55
end_operator
begin_operator
observe p324
2
1 34
0 1
1
0 68 -1 0
55
end_operator
begin_operator
observe p325
2
1 35
0 1
1
0 70 -1 0
55
end_operator
begin_operator
observe p348
2
1 36
0 1
1
0 72 -1 0
55
end_operator
begin_operator
observe p349
2
1 37
0 1
1
0 74 -1 0
55
end_operator
begin_operator
observe p372
2
1 39
0 1
1
0 76 -1 0
55
end_operator
begin_operator
observe p373
2
1 40
0 1
1
0 78 -1 0
55
end_operator
begin_operator
observe p374
2
1 41
0 1
1
0 80 -1 0
55
end_operator
begin_operator
observe p380
2
1 42
0 1
1
0 82 -1 0
55
end_operator
begin_operator
observe p395
2
1 43
0 1
1
0 84 -1 0
55
end_operator
begin_operator
observe p396
2
1 44
0 1
1
0 86 -1 0
55
end_operator
begin_operator
observe p397
2
1 45
0 1
1
0 88 -1 0
55
end_operator
begin_operator
observe p398
2
1 46
0 1
1
0 90 -1 0
55
end_operator
begin_operator
observe p399
2
1 47
0 1
1
0 92 -1 0
55
end_operator
begin_operator
observe p407
2
1 48
0 1
1
0 94 -1 0
55
end_operator
begin_operator
observe p408
2
1 49
0 1
1
0 96 -1 0
55
end_operator
begin_operator
observe p409
2
1 50
0 1
1
0 98 -1 0
55
end_operator
begin_operator
observe p410
2
1 51
0 1
1
0 100 -1 0
55
end_operator
begin_operator
observe p411
2
1 52
0 1
1
0 102 -1 0
55
end_operator
begin_operator
observe p412
2
1 53
0 1
1
0 104 -1 0
55
end_operator
begin_operator
observe p413
2
1 54
0 1
1
0 106 -1 0
55
end_operator
begin_operator
observe p414
2
1 55
0 1
1
0 108 -1 0
55
end_operator
begin_operator
observe p415
2
1 56
0 1
1
0 110 -1 0
55
end_operator
begin_operator
observe p416
2
1 57
0 1
1
0 112 -1 0
55
end_operator
begin_operator
observe p417
2
1 58
0 1
1
0 114 -1 0
55
end_operator
begin_operator
observe p418
2
1 59
0 1
1
0 116 -1 0
55
end_operator
begin_operator
observe p419
2
1 60
0 1
1
0 118 -1 0
55
end_operator
begin_operator
observe p420
2
1 61
0 1
1
0 120 -1 0
55
end_operator
begin_operator
observe p421
2
1 62
0 1
1
0 122 -1 0
55
end_operator
begin_operator
observe p422
2
1 63
0 1
1
0 124 -1 0
55
end_operator
begin_operator
observe p423
2
1 64
0 1
1
0 126 -1 0
55
end_operator
begin_operator
observe p424
2
1 65
0 1
1
0 128 -1 0
55
end_operator
begin_operator
observe p45
2
1 66
0 1
1
0 130 -1 0
55
end_operator
begin_operator
observe p46
2
1 67
0 1
1
0 132 -1 0
55
end_operator
begin_operator
observe p47
2
1 68
0 1
1
0 134 -1 0
55
end_operator
begin_operator
observe p48
2
1 69
0 1
1
0 136 -1 0
55
end_operator
begin_operator
observe p49
2
1 70
0 1
1
0 138 -1 0
55
end_operator
begin_operator
observe p72
2
1 71
0 1
1
0 140 -1 0
55
end_operator
begin_operator
observe p73
2
1 72
0 1
1
0 142 -1 0
55
end_operator
begin_operator
observe p74
2
1 73
0 1
1
0 144 -1 0
55
end_operator
begin_operator
observe p98
2
1 74
0 1
1
0 146 -1 0
55
end_operator
begin_operator
observe p99
2
1 75
0 1
1
0 148 -1 0
55
end_operator
0
