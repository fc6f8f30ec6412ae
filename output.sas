begin_version
3
end_version
begin_metric
1
end_metric
156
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
79
Atom at(p0)
Atom at(p101)
Atom at(p117)
Atom at(p121)
Atom at(p130)
Atom at(p133)
Atom at(p135)
Atom at(p137)
Atom at(p140)
Atom at(p144)
Atom at(p148)
Atom at(p151)
Atom at(p152)
Atom at(p154)
Atom at(p157)
Atom at(p171)
Atom at(p181)
Atom at(p191)
Atom at(p198)
Atom at(p201)
Atom at(p203)
Atom at(p209)
Atom at(p212)
Atom at(p214)
Atom at(p222)
Atom at(p230)
Atom at(p236)
Atom at(p241)
Atom at(p244)
Atom at(p252)
Atom at(p254)
Atom at(p260)
Atom at(p270)
Atom at(p272)
Atom at(p282)
Atom at(p290)
Atom at(p293)
Atom at(p298)
Atom at(p301)
Atom at(p304)
Atom at(p309)
Atom at(p312)
Atom at(p314)
Atom at(p320)
Atom at(p327)
Atom at(p332)
Atom at(p338)
Atom at(p342)
Atom at(p347)
Atom at(p349)
Atom at(p351)
Atom at(p355)
Atom at(p360)
Atom at(p365)
Atom at(p369)
Atom at(p371)
Atom at(p377)
Atom at(p379)
Atom at(p381)
Atom at(p383)
Atom at(p386)
Atom at(p388)
Atom at(p391)
Atom at(p393)
Atom at(p398)
Atom at(p421)
Atom at(p48)
Atom at(p57)
Atom at(p63)
Atom at(p66)
Atom at(p71)
Atom at(p77)
Atom at(p80)
Atom at(p83)
Atom at(p87)
Atom at(p89)
Atom at(p94)
Atom at(p97)
Atom at(p99)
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
begin_variable
var4
-1
2
Atom observed(p97)
NegatedAtom observed(p97)
end_variable
begin_variable
var5
-1
2
Atom done(p97)
NegatedAtom done(p97)
end_variable
begin_variable
var6
-1
2
Atom observed(p94)
NegatedAtom observed(p94)
end_variable
begin_variable
var7
-1
2
Atom done(p94)
NegatedAtom done(p94)
end_variable
begin_variable
var8
-1
2
Atom observed(p89)
NegatedAtom observed(p89)
end_variable
begin_variable
var9
-1
2
Atom done(p89)
NegatedAtom done(p89)
end_variable
begin_variable
var10
-1
2
Atom observed(p87)
NegatedAtom observed(p87)
end_variable
begin_variable
var11
-1
2
Atom done(p87)
NegatedAtom done(p87)
end_variable
begin_variable
var12
-1
2
Atom observed(p83)
NegatedAtom observed(p83)
end_variable
begin_variable
var13
-1
2
Atom done(p83)
NegatedAtom done(p83)
end_variable
begin_variable
var14
-1
2
Atom observed(p80)
NegatedAtom observed(p80)
end_variable
begin_variable
var15
-1
2
Atom done(p80)
NegatedAtom done(p80)
end_variable
begin_variable
var16
-1
2
Atom observed(p77)
NegatedAtom observed(p77)
end_variable
begin_variable
var17
-1
2
Atom done(p77)
NegatedAtom done(p77)
end_variable
begin_variable
var18
-1
2
Atom observed(p71)
NegatedAtom observed(p71)
end_variable
begin_variable
var19
-1
2
Atom done(p71)
NegatedAtom done(p71)
end_variable
begin_variable
var20
-1
2
Atom observed(p66)
NegatedAtom observed(p66)
end_variable
begin_variable
var21
-1
2
Atom done(p66)
NegatedAtom done(p66)
end_variable
begin_variable
var22
-1
2
Atom observed(p63)
NegatedAtom observed(p63)
end_variable
begin_variable
var23
-1
2
Atom done(p63)
NegatedAtom done(p63)
end_variable
begin_variable
var24
-1
2
Atom observed(p57)
NegatedAtom observed(p57)
end_variable
begin_variable
var25
-1
2
Atom done(p57)
NegatedAtom done(p57)
end_variable
begin_variable
var26
-1
2
Atom observed(p48)
NegatedAtom observed(p48)
end_variable
begin_variable
var27
-1
2
Atom done(p48)
NegatedAtom done(p48)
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
var30
-1
2
Atom observed(p398)
NegatedAtom observed(p398)
end_variable
begin_variable
var31
-1
2
Atom done(p398)
NegatedAtom done(p398)
end_variable
begin_variable
var32
-1
2
Atom observed(p393)
NegatedAtom observed(p393)
end_variable
begin_variable
var33
-1
2
Atom done(p393)
NegatedAtom done(p393)
end_variable
begin_variable
var34
-1
2
Atom observed(p391)
NegatedAtom observed(p391)
end_variable
begin_variable
var35
-1
2
Atom done(p391)
NegatedAtom done(p391)
end_variable
begin_variable
var36
-1
2
Atom observed(p388)
NegatedAtom observed(p388)
end_variable
begin_variable
var37
-1
2
Atom done(p388)
NegatedAtom done(p388)
end_variable
begin_variable
var38
-1
2
Atom observed(p386)
NegatedAtom observed(p386)
end_variable
begin_variable
var39
-1
2
Atom done(p386)
NegatedAtom done(p386)
end_variable
begin_variable
var40
-1
2
Atom observed(p383)
NegatedAtom observed(p383)
end_variable
begin_variable
var41
-1
2
Atom done(p383)
NegatedAtom done(p383)
end_variable
begin_variable
var42
-1
2
Atom observed(p381)
NegatedAtom observed(p381)
end_variable
begin_variable
var43
-1
2
Atom done(p381)
NegatedAtom done(p381)
end_variable
begin_variable
var44
-1
2
Atom observed(p379)
NegatedAtom observed(p379)
end_variable
begin_variable
var45
-1
2
Atom done(p379)
NegatedAtom done(p379)
end_variable
begin_variable
var46
-1
2
Atom observed(p377)
NegatedAtom observed(p377)
end_variable
begin_variable
var47
-1
2
Atom done(p377)
NegatedAtom done(p377)
end_variable
begin_variable
var48
-1
2
Atom observed(p371)
NegatedAtom observed(p371)
end_variable
begin_variable
var49
-1
2
Atom done(p371)
NegatedAtom done(p371)
end_variable
begin_variable
var50
-1
2
Atom observed(p369)
NegatedAtom observed(p369)
end_variable
begin_variable
var51
-1
2
Atom done(p369)
NegatedAtom done(p369)
end_variable
begin_variable
var52
-1
2
Atom observed(p365)
NegatedAtom observed(p365)
end_variable
begin_variable
var53
-1
2
Atom done(p365)
NegatedAtom done(p365)
end_variable
begin_variable
var54
-1
2
Atom observed(p360)
NegatedAtom observed(p360)
end_variable
begin_variable
var55
-1
2
Atom done(p360)
NegatedAtom done(p360)
end_variable
begin_variable
var56
-1
2
Atom observed(p355)
NegatedAtom observed(p355)
end_variable
begin_variable
var57
-1
2
Atom done(p355)
NegatedAtom done(p355)
end_variable
begin_variable
var58
-1
2
Atom observed(p351)
NegatedAtom observed(p351)
end_variable
begin_variable
var59
-1
2
Atom done(p351)
NegatedAtom done(p351)
end_variable
begin_variable
var60
-1
2
Atom observed(p349)
NegatedAtom observed(p349)
end_variable
begin_variable
var61
-1
2
Atom done(p349)
NegatedAtom done(p349)
end_variable
begin_variable
var62
-1
2
Atom observed(p347)
NegatedAtom observed(p347)
end_variable
begin_variable
var63
-1
2
Atom done(p347)
NegatedAtom done(p347)
end_variable
begin_variable
var64
-1
2
Atom observed(p342)
NegatedAtom observed(p342)
end_variable
begin_variable
var65
-1
2
Atom done(p342)
NegatedAtom done(p342)
end_variable
begin_variable
var66
-1
2
Atom observed(p338)
NegatedAtom observed(p338)
end_variable
begin_variable
var67
-1
2
Atom done(p338)
NegatedAtom done(p338)
end_variable
begin_variable
var68
-1
2
Atom observed(p332)
NegatedAtom observed(p332)
end_variable
begin_variable
var69
-1
2
Atom done(p332)
NegatedAtom done(p332)
end_variable
begin_variable
var70
-1
2
Atom observed(p327)
NegatedAtom observed(p327)
end_variable
begin_variable
var71
-1
2
Atom done(p327)
NegatedAtom done(p327)
end_variable
begin_variable
var72
-1
2
Atom observed(p320)
NegatedAtom observed(p320)
end_variable
begin_variable
var73
-1
2
Atom done(p320)
NegatedAtom done(p320)
end_variable
begin_variable
var74
-1
2
Atom observed(p314)
NegatedAtom observed(p314)
end_variable
begin_variable
var75
-1
2
Atom done(p314)
NegatedAtom done(p314)
end_variable
begin_variable
var76
-1
2
Atom observed(p312)
NegatedAtom observed(p312)
end_variable
begin_variable
var77
-1
2
Atom done(p312)
NegatedAtom done(p312)
end_variable
begin_variable
var78
-1
2
Atom observed(p309)
NegatedAtom observed(p309)
end_variable
begin_variable
var79
-1
2
Atom done(p309)
NegatedAtom done(p309)
end_variable
begin_variable
var80
-1
2
Atom observed(p304)
NegatedAtom observed(p304)
end_variable
begin_variable
var81
-1
2
Atom done(p304)
NegatedAtom done(p304)
end_variable
begin_variable
var82
-1
2
Atom observed(p301)
NegatedAtom observed(p301)
end_variable
begin_variable
var83
-1
2
Atom done(p301)
NegatedAtom done(p301)
end_variable
begin_variable
var84
-1
2
Atom observed(p298)
NegatedAtom observed(p298)
end_variable
begin_variable
var85
-1
2
Atom done(p298)
NegatedAtom done(p298)
end_variable
begin_variable
var86
-1
2
Atom observed(p293)
NegatedAtom observed(p293)
end_variable
begin_variable
var87
-1
2
Atom done(p293)
NegatedAtom done(p293)
end_variable
begin_variable
var88
-1
2
Atom observed(p290)
NegatedAtom observed(p290)
end_variable
begin_variable
var89
-1
2
Atom done(p290)
NegatedAtom done(p290)
end_variable
begin_variable
var90
-1
2
Atom observed(p282)
NegatedAtom observed(p282)
end_variable
begin_variable
var91
-1
2
Atom done(p282)
NegatedAtom done(p282)
end_variable
begin_variable
var92
-1
2
Atom observed(p272)
NegatedAtom observed(p272)
end_variable
begin_variable
var93
-1
2
Atom done(p272)
NegatedAtom done(p272)
end_variable
begin_variable
var94
-1
2
Atom observed(p270)
NegatedAtom observed(p270)
end_variable
begin_variable
var95
-1
2
Atom done(p270)
NegatedAtom done(p270)
end_variable
begin_variable
var96
-1
2
Atom observed(p260)
NegatedAtom observed(p260)
end_variable
begin_variable
var97
-1
2
Atom done(p260)
NegatedAtom done(p260)
end_variable
begin_variable
var98
-1
2
Atom observed(p254)
NegatedAtom observed(p254)
end_variable
begin_variable
var99
-1
2
Atom done(p254)
NegatedAtom done(p254)
end_variable
begin_variable
var100
-1
2
Atom observed(p252)
NegatedAtom observed(p252)
end_variable
begin_variable
var101
-1
2
Atom done(p252)
NegatedAtom done(p252)
end_variable
begin_variable
var102
-1
2
Atom observed(p244)
NegatedAtom observed(p244)
end_variable
begin_variable
var103
-1
2
Atom done(p244)
NegatedAtom done(p244)
end_variable
begin_variable
var104
-1
2
Atom observed(p241)
NegatedAtom observed(p241)
end_variable
begin_variable
var105
-1
2
Atom done(p241)
NegatedAtom done(p241)
end_variable
begin_variable
var106
-1
2
Atom observed(p236)
NegatedAtom observed(p236)
end_variable
begin_variable
var107
-1
2
Atom done(p236)
NegatedAtom done(p236)
end_variable
begin_variable
var108
-1
2
Atom observed(p230)
NegatedAtom observed(p230)
end_variable
begin_variable
var109
-1
2
Atom done(p230)
NegatedAtom done(p230)
end_variable
begin_variable
var110
-1
2
Atom observed(p222)
NegatedAtom observed(p222)
end_variable
begin_variable
var111
-1
2
Atom done(p222)
NegatedAtom done(p222)
end_variable
begin_variable
var112
-1
2
Atom observed(p214)
NegatedAtom observed(p214)
end_variable
begin_variable
var113
-1
2
Atom done(p214)
NegatedAtom done(p214)
end_variable
begin_variable
var114
-1
2
Atom observed(p212)
NegatedAtom observed(p212)
end_variable
begin_variable
var115
-1
2
Atom done(p212)
NegatedAtom done(p212)
end_variable
begin_variable
var116
-1
2
Atom observed(p209)
NegatedAtom observed(p209)
end_variable
begin_variable
var117
-1
2
Atom done(p209)
NegatedAtom done(p209)
end_variable
begin_variable
var118
-1
2
Atom observed(p203)
NegatedAtom observed(p203)
end_variable
begin_variable
var119
-1
2
Atom done(p203)
NegatedAtom done(p203)
end_variable
begin_variable
var120
-1
2
Atom observed(p201)
NegatedAtom observed(p201)
end_variable
begin_variable
var121
-1
2
Atom done(p201)
NegatedAtom done(p201)
end_variable
begin_variable
var122
-1
2
Atom observed(p198)
NegatedAtom observed(p198)
end_variable
begin_variable
var123
-1
2
Atom done(p198)
NegatedAtom done(p198)
end_variable
begin_variable
var124
-1
2
Atom observed(p191)
NegatedAtom observed(p191)
end_variable
begin_variable
var125
-1
2
Atom done(p191)
NegatedAtom done(p191)
end_variable
begin_variable
var126
-1
2
Atom observed(p171)
NegatedAtom observed(p171)
end_variable
begin_variable
var127
-1
2
Atom done(p171)
NegatedAtom done(p171)
end_variable
begin_variable
var128
-1
2
Atom observed(p157)
NegatedAtom observed(p157)
end_variable
begin_variable
var129
-1
2
Atom done(p157)
NegatedAtom done(p157)
end_variable
begin_variable
var130
-1
2
Atom observed(p154)
NegatedAtom observed(p154)
end_variable
begin_variable
var131
-1
2
Atom done(p154)
NegatedAtom done(p154)
end_variable
begin_variable
var132
-1
2
Atom observed(p152)
NegatedAtom observed(p152)
end_variable
begin_variable
var133
-1
2
Atom done(p152)
NegatedAtom done(p152)
end_variable
begin_variable
var134
-1
2
Atom observed(p151)
NegatedAtom observed(p151)
end_variable
begin_variable
var135
-1
2
Atom done(p151)
NegatedAtom done(p151)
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
var138
-1
2
Atom observed(p144)
NegatedAtom observed(p144)
end_variable
begin_variable
var139
-1
2
Atom done(p144)
NegatedAtom done(p144)
end_variable
begin_variable
var140
-1
2
Atom observed(p140)
NegatedAtom observed(p140)
end_variable
begin_variable
var141
-1
2
Atom done(p140)
NegatedAtom done(p140)
end_variable
begin_variable
var142
-1
2
Atom observed(p137)
NegatedAtom observed(p137)
end_variable
begin_variable
var143
-1
2
Atom done(p137)
NegatedAtom done(p137)
end_variable
begin_variable
var144
-1
2
Atom observed(p135)
NegatedAtom observed(p135)
end_variable
begin_variable
var145
-1
2
Atom done(p135)
NegatedAtom done(p135)
end_variable
begin_variable
var146
-1
2
Atom observed(p133)
NegatedAtom observed(p133)
end_variable
begin_variable
var147
-1
2
Atom done(p133)
NegatedAtom done(p133)
end_variable
begin_variable
var148
-1
2
Atom observed(p130)
NegatedAtom observed(p130)
end_variable
begin_variable
var149
-1
2
Atom done(p130)
NegatedAtom done(p130)
end_variable
begin_variable
var150
-1
2
Atom observed(p121)
NegatedAtom observed(p121)
end_variable
begin_variable
var151
-1
2
Atom done(p121)
NegatedAtom done(p121)
end_variable
begin_variable
var152
-1
2
Atom observed(p117)
NegatedAtom observed(p117)
end_variable
begin_variable
var153
-1
2
Atom done(p117)
NegatedAtom done(p117)
end_variable
begin_variable
var154
-1
2
Atom observed(p101)
NegatedAtom observed(p101)
end_variable
begin_variable
var155
-1
2
Atom done(p101)
NegatedAtom done(p101)
end_variable
0
begin_state
1
16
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
1
1
1
1
1
1
end_state
begin_goal
78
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
151 0
153 0
155 0
end_goal
1079
begin_operator
collect p101
2
0 0
154 0
1
0 155 -1 0
0
end_operator
begin_operator
collect p117
2
0 0
152 0
1
0 153 -1 0
0
end_operator
begin_operator
collect p121
2
0 0
150 0
1
0 151 -1 0
0
end_operator
begin_operator
collect p130
2
0 0
148 0
1
0 149 -1 0
0
end_operator
begin_operator
collect p133
2
0 0
146 0
1
0 147 -1 0
0
end_operator
begin_operator
collect p135
2
0 0
144 0
1
0 145 -1 0
0
end_operator
begin_operator
collect p137
2
0 0
142 0
1
0 143 -1 0
0
end_operator
begin_operator
collect p140
2
0 0
140 0
1
0 141 -1 0
0
end_operator
begin_operator
collect p144
2
0 0
138 0
1
0 139 -1 0
0
end_operator
begin_operator
collect p148
2
0 0
136 0
1
0 137 -1 0
0
end_operator
begin_operator
collect p151
2
0 0
134 0
1
0 135 -1 0
0
end_operator
begin_operator
collect p152
2
0 0
132 0
1
0 133 -1 0
0
end_operator
begin_operator
collect p154
2
0 0
130 0
1
0 131 -1 0
0
end_operator
begin_operator
collect p157
2
0 0
128 0
1
0 129 -1 0
0
end_operator
begin_operator
collect p171
2
0 0
126 0
1
0 127 -1 0
0
end_operator
begin_operator
collect p191
2
0 0
124 0
1
0 125 -1 0
0
end_operator
begin_operator
collect p198
2
0 0
122 0
1
0 123 -1 0
0
end_operator
begin_operator
collect p201
2
0 0
120 0
1
0 121 -1 0
0
end_operator
begin_operator
collect p203
2
0 0
118 0
1
0 119 -1 0
0
end_operator
begin_operator
collect p209
2
0 0
116 0
1
0 117 -1 0
0
end_operator
begin_operator
collect p212
2
0 0
114 0
1
0 115 -1 0
0
end_operator
begin_operator
collect p214
2
0 0
112 0
1
0 113 -1 0
0
end_operator
begin_operator
collect p222
2
0 0
110 0
1
0 111 -1 0
0
end_operator
begin_operator
collect p230
2
0 0
108 0
1
0 109 -1 0
0
end_operator
begin_operator
collect p236
2
0 0
106 0
1
0 107 -1 0
0
end_operator
begin_operator
collect p241
2
0 0
104 0
1
0 105 -1 0
0
end_operator
begin_operator
collect p244
2
0 0
102 0
1
0 103 -1 0
0
end_operator
begin_operator
collect p252
2
0 0
100 0
1
0 101 -1 0
0
end_operator
begin_operator
collect p254
2
0 0
98 0
1
0 99 -1 0
0
end_operator
begin_operator
collect p260
2
0 0
96 0
1
0 97 -1 0
0
end_operator
begin_operator
collect p270
2
0 0
94 0
1
0 95 -1 0
0
end_operator
begin_operator
collect p272
2
0 0
92 0
1
0 93 -1 0
0
end_operator
begin_operator
collect p282
2
0 0
90 0
1
0 91 -1 0
0
end_operator
begin_operator
collect p290
2
0 0
88 0
1
0 89 -1 0
0
end_operator
begin_operator
collect p293
2
0 0
86 0
1
0 87 -1 0
0
end_operator
begin_operator
collect p298
2
0 0
84 0
1
0 85 -1 0
0
end_operator
begin_operator
collect p301
2
0 0
82 0
1
0 83 -1 0
0
end_operator
begin_operator
collect p304
2
0 0
80 0
1
0 81 -1 0
0
end_operator
begin_operator
collect p309
2
0 0
78 0
1
0 79 -1 0
0
end_operator
begin_operator
collect p312
2
0 0
76 0
1
0 77 -1 0
0
end_operator
begin_operator
collect p314
2
0 0
74 0
1
0 75 -1 0
0
end_operator
begin_operator
collect p320
2
0 0
72 0
1
0 73 -1 0
0
end_operator
begin_operator
collect p327
2
0 0
70 0
1
0 71 -1 0
0
end_operator
begin_operator
collect p332
2
0 0
68 0
1
0 69 -1 0
0
end_operator
begin_operator
collect p338
2
0 0
66 0
1
0 67 -1 0
0
end_operator
begin_operator
collect p342
2
0 0
64 0
1
0 65 -1 0
0
end_operator
begin_operator
collect p347
2
0 0
62 0
1
0 63 -1 0
0
end_operator
begin_operator
collect p349
2
0 0
60 0
1
0 61 -1 0
0
end_operator
begin_operator
collect p351
2
0 0
58 0
1
0 59 -1 0
0
end_operator
begin_operator
collect p355
2
0 0
56 0
1
0 57 -1 0
0
end_operator
begin_operator
collect p360
2
0 0
54 0
1
0 55 -1 0
0
end_operator
begin_operator
collect p365
2
0 0
52 0
1
0 53 -1 0
0
end_operator
begin_operator
collect p369
2
0 0
50 0
1
0 51 -1 0
0
end_operator
begin_operator
collect p371
2
0 0
48 0
1
0 49 -1 0
0
end_operator
begin_operator
collect p377
2
0 0
46 0
1
0 47 -1 0
0
end_operator
begin_operator
collect p379
2
0 0
44 0
1
0 45 -1 0
0
end_operator
begin_operator
collect p381
2
0 0
42 0
1
0 43 -1 0
0
end_operator
begin_operator
collect p383
2
0 0
40 0
1
0 41 -1 0
0
end_operator
begin_operator
collect p386
2
0 0
38 0
1
0 39 -1 0
0
end_operator
begin_operator
collect p388
2
0 0
36 0
1
0 37 -1 0
0
end_operator
begin_operator
collect p391
2
0 0
34 0
1
0 35 -1 0
0
end_operator
begin_operator
collect p393
2
0 0
32 0
1
0 33 -1 0
0
end_operator
begin_operator
collect p398
2
0 0
30 0
1
0 31 -1 0
0
end_operator
begin_operator
collect p421
2
0 0
28 0
1
0 29 -1 0
0
end_operator
begin_operator
collect p48
2
0 0
26 0
1
0 27 -1 0
0
end_operator
begin_operator
collect p57
2
0 0
24 0
1
0 25 -1 0
0
end_operator
begin_operator
collect p63
2
0 0
22 0
1
0 23 -1 0
0
end_operator
begin_operator
collect p66
2
0 0
20 0
1
0 21 -1 0
0
end_operator
begin_operator
collect p71
2
0 0
18 0
1
0 19 -1 0
0
end_operator
begin_operator
collect p77
2
0 0
16 0
1
0 17 -1 0
0
end_operator
begin_operator
collect p80
2
0 0
14 0
1
0 15 -1 0
0
end_operator
begin_operator
collect p83
2
0 0
12 0
1
0 13 -1 0
0
end_operator
begin_operator
collect p87
2
0 0
10 0
1
0 11 -1 0
0
end_operator
begin_operator
collect p89
2
0 0
8 0
1
0 9 -1 0
0
end_operator
begin_operator
collect p94
2
0 0
6 0
1
0 7 -1 0
0
end_operator
begin_operator
collect p97
2
0 0
4 0
1
0 5 -1 0
0
end_operator
begin_operator
collect p99
2
0 0
2 0
1
0 3 -1 0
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
forgo p101
1
0 0
1
0 155 -1 0
1591
end_operator
begin_operator
forgo p117
1
0 0
1
0 153 -1 0
1803
end_operator
begin_operator
forgo p121
1
0 0
1
0 151 -1 0
2218
end_operator
begin_operator
forgo p130
1
0 0
1
0 149 -1 0
2075
end_operator
begin_operator
forgo p133
1
0 0
1
0 147 -1 0
1841
end_operator
begin_operator
forgo p135
1
0 0
1
0 145 -1 0
1138
end_operator
begin_operator
forgo p137
1
0 0
1
0 143 -1 0
2083
end_operator
begin_operator
forgo p140
1
0 0
1
0 141 -1 0
2259
end_operator
begin_operator
forgo p144
1
0 0
1
0 139 -1 0
1480
end_operator
begin_operator
forgo p148
1
0 0
1
0 137 -1 0
1642
end_operator
begin_operator
forgo p151
1
0 0
1
0 135 -1 0
1144
end_operator
begin_operator
forgo p152
1
0 0
1
0 133 -1 0
1907
end_operator
begin_operator
forgo p154
1
0 0
1
0 131 -1 0
1074
end_operator
begin_operator
forgo p157
1
0 0
1
0 129 -1 0
1296
end_operator
begin_operator
forgo p171
1
0 0
1
0 127 -1 0
1062
end_operator
begin_operator
forgo p191
1
0 0
1
0 125 -1 0
1327
end_operator
begin_operator
forgo p198
1
0 0
1
0 123 -1 0
1317
end_operator
begin_operator
forgo p201
1
0 0
1
0 121 -1 0
1483
end_operator
begin_operator
forgo p203
1
0 0
1
0 119 -1 0
2219
end_operator
begin_operator
forgo p209
1
0 0
1
0 117 -1 0
1439
end_operator
begin_operator
forgo p212
1
0 0
1
0 115 -1 0
1238
end_operator
begin_operator
forgo p214
1
0 0
1
0 113 -1 0
1571
end_operator
begin_operator
forgo p222
1
0 0
1
0 111 -1 0
1845
end_operator
begin_operator
forgo p230
1
0 0
1
0 109 -1 0
1558
end_operator
begin_operator
forgo p236
1
0 0
1
0 107 -1 0
1945
end_operator
begin_operator
forgo p241
1
0 0
1
0 105 -1 0
1918
end_operator
begin_operator
forgo p244
1
0 0
1
0 103 -1 0
1684
end_operator
begin_operator
forgo p252
1
0 0
1
0 101 -1 0
1832
end_operator
begin_operator
forgo p254
1
0 0
1
0 99 -1 0
1183
end_operator
begin_operator
forgo p260
1
0 0
1
0 97 -1 0
1096
end_operator
begin_operator
forgo p270
1
0 0
1
0 95 -1 0
1268
end_operator
begin_operator
forgo p272
1
0 0
1
0 93 -1 0
2130
end_operator
begin_operator
forgo p282
1
0 0
1
0 91 -1 0
1682
end_operator
begin_operator
forgo p290
1
0 0
1
0 89 -1 0
1445
end_operator
begin_operator
forgo p293
1
0 0
1
0 87 -1 0
1143
end_operator
begin_operator
forgo p298
1
0 0
1
0 85 -1 0
1419
end_operator
begin_operator
forgo p301
1
0 0
1
0 83 -1 0
1433
end_operator
begin_operator
forgo p304
1
0 0
1
0 81 -1 0
2400
end_operator
begin_operator
forgo p309
1
0 0
1
0 79 -1 0
1353
end_operator
begin_operator
forgo p312
1
0 0
1
0 77 -1 0
1732
end_operator
begin_operator
forgo p314
1
0 0
1
0 75 -1 0
1060
end_operator
begin_operator
forgo p320
1
0 0
1
0 73 -1 0
2404
end_operator
begin_operator
forgo p327
1
0 0
1
0 71 -1 0
2085
end_operator
begin_operator
forgo p332
1
0 0
1
0 69 -1 0
2196
end_operator
begin_operator
forgo p338
1
0 0
1
0 67 -1 0
2318
end_operator
begin_operator
forgo p342
1
0 0
1
0 65 -1 0
2143
end_operator
begin_operator
forgo p347
1
0 0
1
0 63 -1 0
1752
end_operator
begin_operator
forgo p349
1
0 0
1
0 61 -1 0
1086
end_operator
begin_operator
forgo p351
1
0 0
1
0 59 -1 0
1199
end_operator
begin_operator
forgo p355
1
0 0
1
0 57 -1 0
1870
end_operator
begin_operator
forgo p360
1
0 0
1
0 55 -1 0
2013
end_operator
begin_operator
forgo p365
1
0 0
1
0 53 -1 0
1891
end_operator
begin_operator
forgo p369
1
0 0
1
0 51 -1 0
1365
end_operator
begin_operator
forgo p371
1
0 0
1
0 49 -1 0
2009
end_operator
begin_operator
forgo p377
1
0 0
1
0 47 -1 0
1653
end_operator
begin_operator
forgo p379
1
0 0
1
0 45 -1 0
1362
end_operator
begin_operator
forgo p381
1
0 0
1
0 43 -1 0
1155
end_operator
begin_operator
forgo p383
1
0 0
1
0 41 -1 0
1597
end_operator
begin_operator
forgo p386
1
0 0
1
0 39 -1 0
1271
end_operator
begin_operator
forgo p388
1
0 0
1
0 37 -1 0
1536
end_operator
begin_operator
forgo p391
1
0 0
1
0 35 -1 0
1244
end_operator
begin_operator
forgo p393
1
0 0
1
0 33 -1 0
1640
end_operator
begin_operator
forgo p398
1
0 0
1
0 31 -1 0
1505
end_operator
begin_operator
forgo p421
1
0 0
1
0 29 -1 0
1130
end_operator
begin_operator
forgo p48
1
0 0
1
0 27 -1 0
1403
end_operator
begin_operator
forgo p57
1
0 0
1
0 25 -1 0
1189
end_operator
begin_operator
forgo p63
1
0 0
1
0 23 -1 0
1258
end_operator
begin_operator
forgo p66
1
0 0
1
0 21 -1 0
1410
end_operator
begin_operator
forgo p71
1
0 0
1
0 19 -1 0
1563
end_operator
begin_operator
forgo p77
1
0 0
1
0 17 -1 0
1334
end_operator
begin_operator
forgo p80
1
0 0
1
0 15 -1 0
1674
end_operator
begin_operator
forgo p83
1
0 0
1
0 13 -1 0
1469
end_operator
begin_operator
forgo p87
1
0 0
1
0 11 -1 0
1609
end_operator
begin_operator
forgo p89
1
0 0
1
0 9 -1 0
1890
end_operator
begin_operator
forgo p94
1
0 0
1
0 7 -1 0
1199
end_operator
begin_operator
forgo p97
1
0 0
1
0 5 -1 0
1927
end_operator
begin_operator
forgo p99
1
0 0
1
0 3 -1 0
1106
end_operator
begin_operator
goto p0 p101
1
0 1
1
0 1 0 1
576
end_operator
begin_operator
goto p0 p117
1
0 1
1
0 1 0 2
2440
end_operator
begin_operator
goto p0 p121
1
0 1
1
0 1 0 3
2994
end_operator
begin_operator
goto p0 p130
1
0 1
1
0 1 0 4
978
end_operator
begin_operator
goto p0 p133
1
0 1
1
0 1 0 5
1319
end_operator
begin_operator
goto p0 p135
1
0 1
1
0 1 0 6
1546
end_operator
begin_operator
goto p0 p137
1
0 1
1
0 1 0 7
1802
end_operator
begin_operator
goto p0 p140
1
0 1
1
0 1 0 8
2186
end_operator
begin_operator
goto p0 p144
1
0 1
1
0 1 0 9
2739
end_operator
begin_operator
goto p0 p148
1
0 1
1
0 1 0 10
3293
end_operator
begin_operator
goto p0 p151
1
0 1
1
0 1 0 11
852
end_operator
begin_operator
goto p0 p152
1
0 1
1
0 1 0 12
875
end_operator
begin_operator
goto p0 p154
1
0 1
1
0 1 0 13
1009
end_operator
begin_operator
goto p0 p157
1
0 1
1
0 1 0 14
1287
end_operator
begin_operator
goto p0 p171
1
0 1
1
0 1 0 15
3038
end_operator
begin_operator
goto p0 p181
1
0 1
1
0 1 0 16
1287
end_operator
begin_operator
goto p0 p191
1
0 1
1
0 1 0 17
2421
end_operator
begin_operator
goto p0 p198
1
0 1
1
0 1 0 18
3337
end_operator
begin_operator
goto p0 p201
1
0 1
1
0 1 0 19
1129
end_operator
begin_operator
goto p0 p203
1
0 1
1
0 1 0 20
1184
end_operator
begin_operator
goto p0 p209
1
0 1
1
0 1 0 21
1678
end_operator
begin_operator
goto p0 p212
1
0 1
1
0 1 0 22
2019
end_operator
begin_operator
goto p0 p214
1
0 1
1
0 1 0 23
2246
end_operator
begin_operator
goto p0 p222
1
0 1
1
0 1 0 24
3242
end_operator
begin_operator
goto p0 p230
1
0 1
1
0 1 0 25
1432
end_operator
begin_operator
goto p0 p236
1
0 1
1
0 1 0 26
1987
end_operator
begin_operator
goto p0 p241
1
0 1
1
0 1 0 27
2555
end_operator
begin_operator
goto p0 p244
1
0 1
1
0 1 0 28
2911
end_operator
begin_operator
goto p0 p252
1
0 1
1
0 1 0 29
1428
end_operator
begin_operator
goto p0 p254
1
0 1
1
0 1 0 30
1493
end_operator
begin_operator
goto p0 p260
1
0 1
1
0 1 0 31
1956
end_operator
begin_operator
goto p0 p270
1
0 1
1
0 1 0 32
3092
end_operator
begin_operator
goto p0 p272
1
0 1
1
0 1 0 33
3348
end_operator
begin_operator
goto p0 p282
1
0 1
1
0 1 0 34
1823
end_operator
begin_operator
goto p0 p290
1
0 1
1
0 1 0 35
2606
end_operator
begin_operator
goto p0 p293
1
0 1
1
0 1 0 36
2947
end_operator
begin_operator
goto p0 p298
1
0 1
1
0 1 0 37
3529
end_operator
begin_operator
goto p0 p301
1
0 1
1
0 1 0 38
1682
end_operator
begin_operator
goto p0 p304
1
0 1
1
0 1 0 39
1749
end_operator
begin_operator
goto p0 p309
1
0 1
1
0 1 0 40
2101
end_operator
begin_operator
goto p0 p312
1
0 1
1
0 1 0 41
2347
end_operator
begin_operator
goto p0 p314
1
0 1
1
0 1 0 42
2574
end_operator
begin_operator
goto p0 p320
1
0 1
1
0 1 0 43
3256
end_operator
begin_operator
goto p0 p327
1
0 1
1
0 1 0 44
1842
end_operator
begin_operator
goto p0 p332
1
0 1
1
0 1 0 45
2051
end_operator
begin_operator
goto p0 p338
1
0 1
1
0 1 0 46
2542
end_operator
begin_operator
goto p0 p342
1
0 1
1
0 1 0 47
2997
end_operator
begin_operator
goto p0 p347
1
0 1
1
0 1 0 48
3565
end_operator
begin_operator
goto p0 p349
1
0 1
1
0 1 0 49
3792
end_operator
begin_operator
goto p0 p351
1
0 1
1
0 1 0 50
1958
end_operator
begin_operator
goto p0 p355
1
0 1
1
0 1 0 51
2058
end_operator
begin_operator
goto p0 p360
1
0 1
1
0 1 0 52
2410
end_operator
begin_operator
goto p0 p365
1
0 1
1
0 1 0 53
2851
end_operator
begin_operator
goto p0 p369
1
0 1
1
0 1 0 54
3306
end_operator
begin_operator
goto p0 p371
1
0 1
1
0 1 0 55
3533
end_operator
begin_operator
goto p0 p377
1
0 1
1
0 1 0 56
2119
end_operator
begin_operator
goto p0 p379
1
0 1
1
0 1 0 57
2164
end_operator
begin_operator
goto p0 p381
1
0 1
1
0 1 0 58
2239
end_operator
begin_operator
goto p0 p383
1
0 1
1
0 1 0 59
2360
end_operator
begin_operator
goto p0 p386
1
0 1
1
0 1 0 60
2606
end_operator
begin_operator
goto p0 p388
1
0 1
1
0 1 0 61
2769
end_operator
begin_operator
goto p0 p391
1
0 1
1
0 1 0 62
3047
end_operator
begin_operator
goto p0 p393
1
0 1
1
0 1 0 63
3274
end_operator
begin_operator
goto p0 p398
1
0 1
1
0 1 0 64
3842
end_operator
begin_operator
goto p0 p421
1
0 1
1
0 1 0 65
3697
end_operator
begin_operator
goto p0 p48
1
0 1
1
0 1 0 66
3203
end_operator
begin_operator
goto p0 p57
1
0 1
1
0 1 0 67
1013
end_operator
begin_operator
goto p0 p63
1
0 1
1
0 1 0 68
1842
end_operator
begin_operator
goto p0 p66
1
0 1
1
0 1 0 69
2257
end_operator
begin_operator
goto p0 p71
1
0 1
1
0 1 0 70
2949
end_operator
begin_operator
goto p0 p77
1
0 1
1
0 1 0 71
505
end_operator
begin_operator
goto p0 p80
1
0 1
1
0 1 0 72
814
end_operator
begin_operator
goto p0 p83
1
0 1
1
0 1 0 73
1184
end_operator
begin_operator
goto p0 p87
1
0 1
1
0 1 0 74
1727
end_operator
begin_operator
goto p0 p89
1
0 1
1
0 1 0 75
2003
end_operator
begin_operator
goto p0 p94
1
0 1
1
0 1 0 76
2695
end_operator
begin_operator
goto p0 p97
1
0 1
1
0 1 0 77
3109
end_operator
begin_operator
goto p0 p99
1
0 1
1
0 1 0 78
3386
end_operator
begin_operator
goto p101 p0
1
0 1
1
0 1 1 0
576
end_operator
begin_operator
goto p101 p130
1
0 1
1
0 1 1 4
576
end_operator
begin_operator
goto p101 p151
1
0 1
1
0 1 1 11
277
end_operator
begin_operator
goto p101 p152
1
0 1
1
0 1 1 12
309
end_operator
begin_operator
goto p101 p154
1
0 1
1
0 1 1 13
505
end_operator
begin_operator
goto p101 p201
1
0 1
1
0 1 1 19
553
end_operator
begin_operator
goto p101 p77
1
0 1
1
0 1 1 71
196
end_operator
begin_operator
goto p101 p80
1
0 1
1
0 1 1 72
576
end_operator
begin_operator
goto p117 p0
1
0 1
1
0 1 2 0
2440
end_operator
begin_operator
goto p117 p121
1
0 1
1
0 1 2 3
553
end_operator
begin_operator
goto p117 p140
1
0 1
1
0 1 2 8
309
end_operator
begin_operator
goto p117 p144
1
0 1
1
0 1 2 9
309
end_operator
begin_operator
goto p117 p191
1
0 1
1
0 1 2 17
437
end_operator
begin_operator
goto p117 p63
1
0 1
1
0 1 2 68
618
end_operator
begin_operator
goto p117 p66
1
0 1
1
0 1 2 69
309
end_operator
begin_operator
goto p117 p89
1
0 1
1
0 1 2 75
437
end_operator
begin_operator
goto p117 p94
1
0 1
1
0 1 2 76
309
end_operator
begin_operator
goto p121 p0
1
0 1
1
0 1 3 0
2994
end_operator
begin_operator
goto p121 p144
1
0 1
1
0 1 3 9
309
end_operator
begin_operator
goto p121 p148
1
0 1
1
0 1 3 10
309
end_operator
begin_operator
goto p121 p171
1
0 1
1
0 1 3 15
277
end_operator
begin_operator
goto p121 p198
1
0 1
1
0 1 3 18
505
end_operator
begin_operator
goto p121 p71
1
0 1
1
0 1 3 70
277
end_operator
begin_operator
goto p121 p94
1
0 1
1
0 1 3 76
309
end_operator
begin_operator
goto p121 p97
1
0 1
1
0 1 3 77
196
end_operator
begin_operator
goto p121 p99
1
0 1
1
0 1 3 78
437
end_operator
begin_operator
goto p130 p0
1
0 1
1
0 1 4 0
978
end_operator
begin_operator
goto p130 p133
1
0 1
1
0 1 4 5
415
end_operator
begin_operator
goto p130 p152
1
0 1
1
0 1 4 12
437
end_operator
begin_operator
goto p130 p154
1
0 1
1
0 1 4 13
196
end_operator
begin_operator
goto p130 p157
1
0 1
1
0 1 4 14
309
end_operator
begin_operator
goto p130 p181
1
0 1
1
0 1 4 16
309
end_operator
begin_operator
goto p130 p77
1
0 1
1
0 1 4 71
505
end_operator
begin_operator
goto p130 p80
1
0 1
1
0 1 4 72
277
end_operator
begin_operator
goto p130 p83
1
0 1
1
0 1 4 73
505
end_operator
begin_operator
goto p133 p0
1
0 1
1
0 1 5 0
1319
end_operator
begin_operator
goto p133 p130
1
0 1
1
0 1 5 4
415
end_operator
begin_operator
goto p133 p135
1
0 1
1
0 1 5 6
277
end_operator
begin_operator
goto p133 p157
1
0 1
1
0 1 5 14
196
end_operator
begin_operator
goto p133 p181
1
0 1
1
0 1 5 16
391
end_operator
begin_operator
goto p133 p209
1
0 1
1
0 1 5 21
437
end_operator
begin_operator
goto p133 p57
1
0 1
1
0 1 5 67
437
end_operator
begin_operator
goto p133 p80
1
0 1
1
0 1 5 72
505
end_operator
begin_operator
goto p133 p83
1
0 1
1
0 1 5 73
277
end_operator
begin_operator
goto p135 p0
1
0 1
1
0 1 6 0
1546
end_operator
begin_operator
goto p135 p133
1
0 1
1
0 1 6 5
277
end_operator
begin_operator
goto p135 p137
1
0 1
1
0 1 6 7
277
end_operator
begin_operator
goto p135 p157
1
0 1
1
0 1 6 14
437
end_operator
begin_operator
goto p135 p209
1
0 1
1
0 1 6 21
437
end_operator
begin_operator
goto p135 p212
1
0 1
1
0 1 6 22
505
end_operator
begin_operator
goto p135 p236
1
0 1
1
0 1 6 26
576
end_operator
begin_operator
goto p135 p83
1
0 1
1
0 1 6 73
391
end_operator
begin_operator
goto p135 p87
1
0 1
1
0 1 6 74
391
end_operator
begin_operator
goto p137 p0
1
0 1
1
0 1 7 0
1802
end_operator
begin_operator
goto p137 p133
1
0 1
1
0 1 7 5
553
end_operator
begin_operator
goto p137 p135
1
0 1
1
0 1 7 6
277
end_operator
begin_operator
goto p137 p140
1
0 1
1
0 1 7 8
415
end_operator
begin_operator
goto p137 p212
1
0 1
1
0 1 7 22
415
end_operator
begin_operator
goto p137 p214
1
0 1
1
0 1 7 23
505
end_operator
begin_operator
goto p137 p63
1
0 1
1
0 1 7 68
437
end_operator
begin_operator
goto p137 p87
1
0 1
1
0 1 7 74
277
end_operator
begin_operator
goto p137 p89
1
0 1
1
0 1 7 75
391
end_operator
begin_operator
goto p140 p0
1
0 1
1
0 1 8 0
2186
end_operator
begin_operator
goto p140 p117
1
0 1
1
0 1 8 2
309
end_operator
begin_operator
goto p140 p137
1
0 1
1
0 1 8 7
415
end_operator
begin_operator
goto p140 p191
1
0 1
1
0 1 8 17
309
end_operator
begin_operator
goto p140 p214
1
0 1
1
0 1 8 23
437
end_operator
begin_operator
goto p140 p63
1
0 1
1
0 1 8 68
505
end_operator
begin_operator
goto p140 p66
1
0 1
1
0 1 8 69
437
end_operator
begin_operator
goto p140 p87
1
0 1
1
0 1 8 74
505
end_operator
begin_operator
goto p140 p89
1
0 1
1
0 1 8 75
309
end_operator
begin_operator
goto p144 p0
1
0 1
1
0 1 9 0
2739
end_operator
begin_operator
goto p144 p117
1
0 1
1
0 1 9 2
309
end_operator
begin_operator
goto p144 p121
1
0 1
1
0 1 9 3
309
end_operator
begin_operator
goto p144 p148
1
0 1
1
0 1 9 10
553
end_operator
begin_operator
goto p144 p171
1
0 1
1
0 1 9 15
309
end_operator
begin_operator
goto p144 p191
1
0 1
1
0 1 9 17
505
end_operator
begin_operator
goto p144 p71
1
0 1
1
0 1 9 70
505
end_operator
begin_operator
goto p144 p94
1
0 1
1
0 1 9 76
277
end_operator
begin_operator
goto p144 p97
1
0 1
1
0 1 9 77
505
end_operator
begin_operator
goto p148 p0
1
0 1
1
0 1 10 0
3293
end_operator
begin_operator
goto p148 p121
1
0 1
1
0 1 10 3
309
end_operator
begin_operator
goto p148 p144
1
0 1
1
0 1 10 9
553
end_operator
begin_operator
goto p148 p171
1
0 1
1
0 1 10 15
309
end_operator
begin_operator
goto p148 p198
1
0 1
1
0 1 10 18
277
end_operator
begin_operator
goto p148 p222
1
0 1
1
0 1 10 24
437
end_operator
begin_operator
goto p148 p71
1
0 1
1
0 1 10 70
505
end_operator
begin_operator
goto p148 p97
1
0 1
1
0 1 10 77
309
end_operator
begin_operator
goto p148 p99
1
0 1
1
0 1 10 78
309
end_operator
begin_operator
goto p151 p0
1
0 1
1
0 1 11 0
852
end_operator
begin_operator
goto p151 p101
1
0 1
1
0 1 11 1
277
end_operator
begin_operator
goto p151 p130
1
0 1
1
0 1 11 4
576
end_operator
begin_operator
goto p151 p152
1
0 1
1
0 1 11 12
138
end_operator
begin_operator
goto p151 p154
1
0 1
1
0 1 11 13
415
end_operator
begin_operator
goto p151 p201
1
0 1
1
0 1 11 19
277
end_operator
begin_operator
goto p151 p203
1
0 1
1
0 1 11 20
391
end_operator
begin_operator
goto p151 p252
1
0 1
1
0 1 11 29
576
end_operator
begin_operator
goto p151 p77
1
0 1
1
0 1 11 71
437
end_operator
begin_operator
goto p152 p0
1
0 1
1
0 1 12 0
875
end_operator
begin_operator
goto p152 p101
1
0 1
1
0 1 12 1
309
end_operator
begin_operator
goto p152 p130
1
0 1
1
0 1 12 4
437
end_operator
begin_operator
goto p152 p151
1
0 1
1
0 1 12 11
138
end_operator
begin_operator
goto p152 p154
1
0 1
1
0 1 12 13
277
end_operator
begin_operator
goto p152 p201
1
0 1
1
0 1 12 19
309
end_operator
begin_operator
goto p152 p203
1
0 1
1
0 1 12 20
309
end_operator
begin_operator
goto p152 p252
1
0 1
1
0 1 12 29
553
end_operator
begin_operator
goto p152 p77
1
0 1
1
0 1 12 71
415
end_operator
begin_operator
goto p154 p0
1
0 1
1
0 1 13 0
1009
end_operator
begin_operator
goto p154 p130
1
0 1
1
0 1 13 4
196
end_operator
begin_operator
goto p154 p151
1
0 1
1
0 1 13 11
415
end_operator
begin_operator
goto p154 p152
1
0 1
1
0 1 13 12
277
end_operator
begin_operator
goto p154 p157
1
0 1
1
0 1 13 14
415
end_operator
begin_operator
goto p154 p181
1
0 1
1
0 1 13 16
309
end_operator
begin_operator
goto p154 p203
1
0 1
1
0 1 13 20
309
end_operator
begin_operator
goto p154 p230
1
0 1
1
0 1 13 25
437
end_operator
begin_operator
goto p154 p80
1
0 1
1
0 1 13 72
437
end_operator
begin_operator
goto p157 p0
1
0 1
1
0 1 14 0
1287
end_operator
begin_operator
goto p157 p130
1
0 1
1
0 1 14 4
309
end_operator
begin_operator
goto p157 p133
1
0 1
1
0 1 14 5
196
end_operator
begin_operator
goto p157 p135
1
0 1
1
0 1 14 6
437
end_operator
begin_operator
goto p157 p154
1
0 1
1
0 1 14 13
415
end_operator
begin_operator
goto p157 p181
1
0 1
1
0 1 14 16
196
end_operator
begin_operator
goto p157 p209
1
0 1
1
0 1 14 21
391
end_operator
begin_operator
goto p157 p230
1
0 1
1
0 1 14 25
505
end_operator
begin_operator
goto p157 p83
1
0 1
1
0 1 14 73
437
end_operator
begin_operator
goto p171 p0
1
0 1
1
0 1 15 0
3038
end_operator
begin_operator
goto p171 p121
1
0 1
1
0 1 15 3
277
end_operator
begin_operator
goto p171 p144
1
0 1
1
0 1 15 9
309
end_operator
begin_operator
goto p171 p148
1
0 1
1
0 1 15 10
309
end_operator
begin_operator
goto p171 p198
1
0 1
1
0 1 15 18
309
end_operator
begin_operator
goto p171 p222
1
0 1
1
0 1 15 24
309
end_operator
begin_operator
goto p171 p244
1
0 1
1
0 1 15 28
505
end_operator
begin_operator
goto p171 p94
1
0 1
1
0 1 15 76
505
end_operator
begin_operator
goto p171 p97
1
0 1
1
0 1 15 77
437
end_operator
begin_operator
goto p181 p0
1
0 1
1
0 1 16 0
1287
end_operator
begin_operator
goto p181 p101
1
0 1
1
0 1 16 1
814
end_operator
begin_operator
goto p181 p117
1
0 1
1
0 1 16 2
1588
end_operator
begin_operator
goto p181 p121
1
0 1
1
0 1 16 3
2141
end_operator
begin_operator
goto p181 p130
1
0 1
1
0 1 16 4
309
end_operator
begin_operator
goto p181 p133
1
0 1
1
0 1 16 5
391
end_operator
begin_operator
goto p181 p135
1
0 1
1
0 1 16 6
618
end_operator
begin_operator
goto p181 p137
1
0 1
1
0 1 16 7
875
end_operator
begin_operator
goto p181 p140
1
0 1
1
0 1 16 8
1289
end_operator
begin_operator
goto p181 p144
1
0 1
1
0 1 16 9
1842
end_operator
begin_operator
goto p181 p148
1
0 1
1
0 1 16 10
2396
end_operator
begin_operator
goto p181 p151
1
0 1
1
0 1 16 11
714
end_operator
begin_operator
goto p181 p152
1
0 1
1
0 1 16 12
576
end_operator
begin_operator
goto p181 p154
1
0 1
1
0 1 16 13
309
end_operator
begin_operator
goto p181 p157
1
0 1
1
0 1 16 14
196
end_operator
begin_operator
goto p181 p171
1
0 1
1
0 1 16 15
2097
end_operator
begin_operator
goto p181 p191
1
0 1
1
0 1 16 17
1383
end_operator
begin_operator
goto p181 p198
1
0 1
1
0 1 16 18
2351
end_operator
begin_operator
goto p181 p201
1
0 1
1
0 1 16 19
714
end_operator
begin_operator
goto p181 p203
1
0 1
1
0 1 16 20
437
end_operator
begin_operator
goto p181 p209
1
0 1
1
0 1 16 21
437
end_operator
begin_operator
goto p181 p212
1
0 1
1
0 1 16 22
852
end_operator
begin_operator
goto p181 p214
1
0 1
1
0 1 16 23
1129
end_operator
begin_operator
goto p181 p222
1
0 1
1
0 1 16 24
2235
end_operator
begin_operator
goto p181 p230
1
0 1
1
0 1 16 25
309
end_operator
begin_operator
goto p181 p236
1
0 1
1
0 1 16 26
746
end_operator
begin_operator
goto p181 p241
1
0 1
1
0 1 16 27
1428
end_operator
begin_operator
goto p181 p244
1
0 1
1
0 1 16 28
1842
end_operator
begin_operator
goto p181 p252
1
0 1
1
0 1 16 29
700
end_operator
begin_operator
goto p181 p254
1
0 1
1
0 1 16 30
505
end_operator
begin_operator
goto p181 p260
1
0 1
1
0 1 16 31
700
end_operator
begin_operator
goto p181 p270
1
0 1
1
0 1 16 32
2003
end_operator
begin_operator
goto p181 p272
1
0 1
1
0 1 16 33
2280
end_operator
begin_operator
goto p181 p282
1
0 1
1
0 1 16 34
576
end_operator
begin_operator
goto p181 p290
1
0 1
1
0 1 16 35
1365
end_operator
begin_operator
goto p181 p293
1
0 1
1
0 1 16 36
1749
end_operator
begin_operator
goto p181 p298
1
0 1
1
0 1 16 37
2440
end_operator
begin_operator
goto p181 p301
1
0 1
1
0 1 16 38
978
end_operator
begin_operator
goto p181 p304
1
0 1
1
0 1 16 39
746
end_operator
begin_operator
goto p181 p309
1
0 1
1
0 1 16 40
814
end_operator
begin_operator
goto p181 p312
1
0 1
1
0 1 16 41
1091
end_operator
begin_operator
goto p181 p314
1
0 1
1
0 1 16 42
1319
end_operator
begin_operator
goto p181 p320
1
0 1
1
0 1 16 43
2058
end_operator
begin_operator
goto p181 p327
1
0 1
1
0 1 16 44
1009
end_operator
begin_operator
goto p181 p332
1
0 1
1
0 1 16 45
852
end_operator
begin_operator
goto p181 p338
1
0 1
1
0 1 16 46
1287
end_operator
begin_operator
goto p181 p342
1
0 1
1
0 1 16 47
1742
end_operator
begin_operator
goto p181 p347
1
0 1
1
0 1 16 48
2367
end_operator
begin_operator
goto p181 p349
1
0 1
1
0 1 16 49
2624
end_operator
begin_operator
goto p181 p351
1
0 1
1
0 1 16 50
1205
end_operator
begin_operator
goto p181 p355
1
0 1
1
0 1 16 51
990
end_operator
begin_operator
goto p181 p360
1
0 1
1
0 1 16 52
1123
end_operator
begin_operator
goto p181 p365
1
0 1
1
0 1 16 53
1596
end_operator
begin_operator
goto p181 p369
1
0 1
1
0 1 16 54
2051
end_operator
begin_operator
goto p181 p371
1
0 1
1
0 1 16 55
2292
end_operator
begin_operator
goto p181 p377
1
0 1
1
0 1 16 56
1237
end_operator
begin_operator
goto p181 p379
1
0 1
1
0 1 16 57
1151
end_operator
begin_operator
goto p181 p381
1
0 1
1
0 1 16 58
1106
end_operator
begin_operator
goto p181 p383
1
0 1
1
0 1 16 59
1151
end_operator
begin_operator
goto p181 p386
1
0 1
1
0 1 16 60
1319
end_operator
begin_operator
goto p181 p388
1
0 1
1
0 1 16 61
1482
end_operator
begin_operator
goto p181 p391
1
0 1
1
0 1 16 62
1792
end_operator
begin_operator
goto p181 p393
1
0 1
1
0 1 16 63
2019
end_operator
begin_operator
goto p181 p398
1
0 1
1
0 1 16 64
2602
end_operator
begin_operator
goto p181 p421
1
0 1
1
0 1 16 65
2442
end_operator
begin_operator
goto p181 p48
1
0 1
1
0 1 16 66
2496
end_operator
begin_operator
goto p181 p57
1
0 1
1
0 1 16 67
714
end_operator
begin_operator
goto p181 p63
1
0 1
1
0 1 16 68
1205
end_operator
begin_operator
goto p181 p66
1
0 1
1
0 1 16 69
1546
end_operator
begin_operator
goto p181 p71
1
0 1
1
0 1 16 70
2186
end_operator
begin_operator
goto p181 p77
1
0 1
1
0 1 16 71
782
end_operator
begin_operator
goto p181 p80
1
0 1
1
0 1 16 72
576
end_operator
begin_operator
goto p181 p83
1
0 1
1
0 1 16 73
618
end_operator
begin_operator
goto p181 p87
1
0 1
1
0 1 16 74
1009
end_operator
begin_operator
goto p181 p89
1
0 1
1
0 1 16 75
1237
end_operator
begin_operator
goto p181 p94
1
0 1
1
0 1 16 76
1887
end_operator
begin_operator
goto p181 p97
1
0 1
1
0 1 16 77
2302
end_operator
begin_operator
goto p181 p99
1
0 1
1
0 1 16 78
2579
end_operator
begin_operator
goto p191 p0
1
0 1
1
0 1 17 0
2421
end_operator
begin_operator
goto p191 p117
1
0 1
1
0 1 17 2
437
end_operator
begin_operator
goto p191 p140
1
0 1
1
0 1 17 8
309
end_operator
begin_operator
goto p191 p144
1
0 1
1
0 1 17 9
505
end_operator
begin_operator
goto p191 p212
1
0 1
1
0 1 17 22
576
end_operator
begin_operator
goto p191 p214
1
0 1
1
0 1 17 23
309
end_operator
begin_operator
goto p191 p241
1
0 1
1
0 1 17 27
277
end_operator
begin_operator
goto p191 p244
1
0 1
1
0 1 17 28
505
end_operator
begin_operator
goto p191 p290
1
0 1
1
0 1 17 35
576
end_operator
begin_operator
goto p198 p0
1
0 1
1
0 1 18 0
3337
end_operator
begin_operator
goto p198 p121
1
0 1
1
0 1 18 3
505
end_operator
begin_operator
goto p198 p148
1
0 1
1
0 1 18 10
277
end_operator
begin_operator
goto p198 p171
1
0 1
1
0 1 18 15
309
end_operator
begin_operator
goto p198 p222
1
0 1
1
0 1 18 24
196
end_operator
begin_operator
goto p198 p272
1
0 1
1
0 1 18 33
437
end_operator
begin_operator
goto p198 p298
1
0 1
1
0 1 18 37
553
end_operator
begin_operator
goto p198 p97
1
0 1
1
0 1 18 77
576
end_operator
begin_operator
goto p198 p99
1
0 1
1
0 1 18 78
576
end_operator
begin_operator
goto p201 p0
1
0 1
1
0 1 19 0
1129
end_operator
begin_operator
goto p201 p101
1
0 1
1
0 1 19 1
553
end_operator
begin_operator
goto p201 p151
1
0 1
1
0 1 19 11
277
end_operator
begin_operator
goto p201 p152
1
0 1
1
0 1 19 12
309
end_operator
begin_operator
goto p201 p154
1
0 1
1
0 1 19 13
505
end_operator
begin_operator
goto p201 p203
1
0 1
1
0 1 19 20
277
end_operator
begin_operator
goto p201 p252
1
0 1
1
0 1 19 29
309
end_operator
begin_operator
goto p201 p254
1
0 1
1
0 1 19 30
505
end_operator
begin_operator
goto p201 p301
1
0 1
1
0 1 19 38
553
end_operator
begin_operator
goto p203 p0
1
0 1
1
0 1 20 0
1184
end_operator
begin_operator
goto p203 p151
1
0 1
1
0 1 20 11
391
end_operator
begin_operator
goto p203 p152
1
0 1
1
0 1 20 12
309
end_operator
begin_operator
goto p203 p154
1
0 1
1
0 1 20 13
309
end_operator
begin_operator
goto p203 p181
1
0 1
1
0 1 20 16
437
end_operator
begin_operator
goto p203 p201
1
0 1
1
0 1 20 19
277
end_operator
begin_operator
goto p203 p230
1
0 1
1
0 1 20 25
309
end_operator
begin_operator
goto p203 p252
1
0 1
1
0 1 20 29
309
end_operator
begin_operator
goto p203 p254
1
0 1
1
0 1 20 30
309
end_operator
begin_operator
goto p209 p0
1
0 1
1
0 1 21 0
1678
end_operator
begin_operator
goto p209 p133
1
0 1
1
0 1 21 5
437
end_operator
begin_operator
goto p209 p135
1
0 1
1
0 1 21 6
437
end_operator
begin_operator
goto p209 p157
1
0 1
1
0 1 21 14
391
end_operator
begin_operator
goto p209 p181
1
0 1
1
0 1 21 16
437
end_operator
begin_operator
goto p209 p212
1
0 1
1
0 1 21 22
415
end_operator
begin_operator
goto p209 p236
1
0 1
1
0 1 21 26
309
end_operator
begin_operator
goto p209 p260
1
0 1
1
0 1 21 31
309
end_operator
begin_operator
goto p209 p282
1
0 1
1
0 1 21 34
505
end_operator
begin_operator
goto p212 p0
1
0 1
1
0 1 22 0
2019
end_operator
begin_operator
goto p212 p135
1
0 1
1
0 1 22 6
505
end_operator
begin_operator
goto p212 p137
1
0 1
1
0 1 22 7
415
end_operator
begin_operator
goto p212 p191
1
0 1
1
0 1 22 17
576
end_operator
begin_operator
goto p212 p209
1
0 1
1
0 1 22 21
415
end_operator
begin_operator
goto p212 p214
1
0 1
1
0 1 22 23
277
end_operator
begin_operator
goto p212 p236
1
0 1
1
0 1 22 26
196
end_operator
begin_operator
goto p212 p260
1
0 1
1
0 1 22 31
391
end_operator
begin_operator
goto p212 p312
1
0 1
1
0 1 22 41
553
end_operator
begin_operator
goto p214 p0
1
0 1
1
0 1 23 0
2246
end_operator
begin_operator
goto p214 p137
1
0 1
1
0 1 23 7
505
end_operator
begin_operator
goto p214 p140
1
0 1
1
0 1 23 8
437
end_operator
begin_operator
goto p214 p191
1
0 1
1
0 1 23 17
309
end_operator
begin_operator
goto p214 p212
1
0 1
1
0 1 23 22
277
end_operator
begin_operator
goto p214 p236
1
0 1
1
0 1 23 26
437
end_operator
begin_operator
goto p214 p241
1
0 1
1
0 1 23 27
309
end_operator
begin_operator
goto p214 p290
1
0 1
1
0 1 23 35
437
end_operator
begin_operator
goto p214 p314
1
0 1
1
0 1 23 42
553
end_operator
begin_operator
goto p222 p0
1
0 1
1
0 1 24 0
3242
end_operator
begin_operator
goto p222 p121
1
0 1
1
0 1 24 3
576
end_operator
begin_operator
goto p222 p148
1
0 1
1
0 1 24 10
437
end_operator
begin_operator
goto p222 p171
1
0 1
1
0 1 24 15
309
end_operator
begin_operator
goto p222 p198
1
0 1
1
0 1 24 18
196
end_operator
begin_operator
goto p222 p244
1
0 1
1
0 1 24 28
437
end_operator
begin_operator
goto p222 p270
1
0 1
1
0 1 24 32
391
end_operator
begin_operator
goto p222 p272
1
0 1
1
0 1 24 33
277
end_operator
begin_operator
goto p222 p298
1
0 1
1
0 1 24 37
437
end_operator
begin_operator
goto p230 p0
1
0 1
1
0 1 25 0
1432
end_operator
begin_operator
goto p230 p154
1
0 1
1
0 1 25 13
437
end_operator
begin_operator
goto p230 p157
1
0 1
1
0 1 25 14
505
end_operator
begin_operator
goto p230 p181
1
0 1
1
0 1 25 16
309
end_operator
begin_operator
goto p230 p203
1
0 1
1
0 1 25 20
309
end_operator
begin_operator
goto p230 p252
1
0 1
1
0 1 25 29
437
end_operator
begin_operator
goto p230 p254
1
0 1
1
0 1 25 30
196
end_operator
begin_operator
goto p230 p282
1
0 1
1
0 1 25 34
391
end_operator
begin_operator
goto p230 p304
1
0 1
1
0 1 25 39
437
end_operator
begin_operator
goto p236 p0
1
0 1
1
0 1 26 0
1987
end_operator
begin_operator
goto p236 p135
1
0 1
1
0 1 26 6
576
end_operator
begin_operator
goto p236 p137
1
0 1
1
0 1 26 7
576
end_operator
begin_operator
goto p236 p209
1
0 1
1
0 1 26 21
309
end_operator
begin_operator
goto p236 p212
1
0 1
1
0 1 26 22
196
end_operator
begin_operator
goto p236 p214
1
0 1
1
0 1 26 23
437
end_operator
begin_operator
goto p236 p260
1
0 1
1
0 1 26 31
196
end_operator
begin_operator
goto p236 p309
1
0 1
1
0 1 26 40
505
end_operator
begin_operator
goto p236 p312
1
0 1
1
0 1 26 41
437
end_operator
begin_operator
goto p241 p0
1
0 1
1
0 1 27 0
2555
end_operator
begin_operator
goto p241 p191
1
0 1
1
0 1 27 17
277
end_operator
begin_operator
goto p241 p212
1
0 1
1
0 1 27 22
576
end_operator
begin_operator
goto p241 p214
1
0 1
1
0 1 27 23
309
end_operator
begin_operator
goto p241 p244
1
0 1
1
0 1 27 28
415
end_operator
begin_operator
goto p241 p270
1
0 1
1
0 1 27 32
576
end_operator
begin_operator
goto p241 p290
1
0 1
1
0 1 27 35
309
end_operator
begin_operator
goto p241 p293
1
0 1
1
0 1 27 36
391
end_operator
begin_operator
goto p241 p314
1
0 1
1
0 1 27 42
505
end_operator
begin_operator
goto p244 p0
1
0 1
1
0 1 28 0
2911
end_operator
begin_operator
goto p244 p171
1
0 1
1
0 1 28 15
505
end_operator
begin_operator
goto p244 p191
1
0 1
1
0 1 28 17
505
end_operator
begin_operator
goto p244 p222
1
0 1
1
0 1 28 24
437
end_operator
begin_operator
goto p244 p241
1
0 1
1
0 1 28 27
415
end_operator
begin_operator
goto p244 p270
1
0 1
1
0 1 28 32
196
end_operator
begin_operator
goto p244 p272
1
0 1
1
0 1 28 33
437
end_operator
begin_operator
goto p244 p293
1
0 1
1
0 1 28 36
309
end_operator
begin_operator
goto p244 p320
1
0 1
1
0 1 28 43
437
end_operator
begin_operator
goto p252 p0
1
0 1
1
0 1 29 0
1428
end_operator
begin_operator
goto p252 p152
1
0 1
1
0 1 29 12
553
end_operator
begin_operator
goto p252 p201
1
0 1
1
0 1 29 19
309
end_operator
begin_operator
goto p252 p203
1
0 1
1
0 1 29 20
309
end_operator
begin_operator
goto p252 p230
1
0 1
1
0 1 29 25
437
end_operator
begin_operator
goto p252 p254
1
0 1
1
0 1 29 30
277
end_operator
begin_operator
goto p252 p301
1
0 1
1
0 1 29 38
309
end_operator
begin_operator
goto p252 p304
1
0 1
1
0 1 29 39
391
end_operator
begin_operator
goto p252 p327
1
0 1
1
0 1 29 44
415
end_operator
begin_operator
goto p254 p0
1
0 1
1
0 1 30 0
1493
end_operator
begin_operator
goto p254 p181
1
0 1
1
0 1 30 16
505
end_operator
begin_operator
goto p254 p201
1
0 1
1
0 1 30 19
505
end_operator
begin_operator
goto p254 p203
1
0 1
1
0 1 30 20
309
end_operator
begin_operator
goto p254 p230
1
0 1
1
0 1 30 25
196
end_operator
begin_operator
goto p254 p252
1
0 1
1
0 1 30 29
277
end_operator
begin_operator
goto p254 p282
1
0 1
1
0 1 30 34
437
end_operator
begin_operator
goto p254 p301
1
0 1
1
0 1 30 38
505
end_operator
begin_operator
goto p254 p304
1
0 1
1
0 1 30 39
277
end_operator
begin_operator
goto p260 p0
1
0 1
1
0 1 31 0
1956
end_operator
begin_operator
goto p260 p209
1
0 1
1
0 1 31 21
309
end_operator
begin_operator
goto p260 p212
1
0 1
1
0 1 31 22
391
end_operator
begin_operator
goto p260 p236
1
0 1
1
0 1 31 26
196
end_operator
begin_operator
goto p260 p282
1
0 1
1
0 1 31 34
437
end_operator
begin_operator
goto p260 p309
1
0 1
1
0 1 31 40
309
end_operator
begin_operator
goto p260 p312
1
0 1
1
0 1 31 41
391
end_operator
begin_operator
goto p260 p338
1
0 1
1
0 1 31 46
587
end_operator
begin_operator
goto p260 p360
1
0 1
1
0 1 31 52
553
end_operator
begin_operator
goto p270 p0
1
0 1
1
0 1 32 0
3092
end_operator
begin_operator
goto p270 p222
1
0 1
1
0 1 32 24
391
end_operator
begin_operator
goto p270 p244
1
0 1
1
0 1 32 28
196
end_operator
begin_operator
goto p270 p272
1
0 1
1
0 1 32 33
277
end_operator
begin_operator
goto p270 p293
1
0 1
1
0 1 32 36
309
end_operator
begin_operator
goto p270 p298
1
0 1
1
0 1 32 37
437
end_operator
begin_operator
goto p270 p320
1
0 1
1
0 1 32 43
277
end_operator
begin_operator
goto p270 p347
1
0 1
1
0 1 32 48
505
end_operator
begin_operator
goto p270 p371
1
0 1
1
0 1 32 55
576
end_operator
begin_operator
goto p272 p0
1
0 1
1
0 1 33 0
3348
end_operator
begin_operator
goto p272 p198
1
0 1
1
0 1 33 18
437
end_operator
begin_operator
goto p272 p222
1
0 1
1
0 1 33 24
277
end_operator
begin_operator
goto p272 p244
1
0 1
1
0 1 33 28
437
end_operator
begin_operator
goto p272 p270
1
0 1
1
0 1 33 32
277
end_operator
begin_operator
goto p272 p298
1
0 1
1
0 1 33 37
196
end_operator
begin_operator
goto p272 p320
1
0 1
1
0 1 33 43
391
end_operator
begin_operator
goto p272 p347
1
0 1
1
0 1 33 48
415
end_operator
begin_operator
goto p272 p349
1
0 1
1
0 1 33 49
505
end_operator
begin_operator
goto p282 p0
1
0 1
1
0 1 34 0
1823
end_operator
begin_operator
goto p282 p209
1
0 1
1
0 1 34 21
505
end_operator
begin_operator
goto p282 p230
1
0 1
1
0 1 34 25
391
end_operator
begin_operator
goto p282 p254
1
0 1
1
0 1 34 30
437
end_operator
begin_operator
goto p282 p260
1
0 1
1
0 1 34 31
437
end_operator
begin_operator
goto p282 p304
1
0 1
1
0 1 34 39
437
end_operator
begin_operator
goto p282 p309
1
0 1
1
0 1 34 40
309
end_operator
begin_operator
goto p282 p332
1
0 1
1
0 1 34 45
277
end_operator
begin_operator
goto p282 p355
1
0 1
1
0 1 34 51
505
end_operator
begin_operator
goto p290 p0
1
0 1
1
0 1 35 0
2606
end_operator
begin_operator
goto p290 p214
1
0 1
1
0 1 35 23
437
end_operator
begin_operator
goto p290 p241
1
0 1
1
0 1 35 27
309
end_operator
begin_operator
goto p290 p293
1
0 1
1
0 1 35 36
415
end_operator
begin_operator
goto p290 p312
1
0 1
1
0 1 35 41
437
end_operator
begin_operator
goto p290 p314
1
0 1
1
0 1 35 42
196
end_operator
begin_operator
goto p290 p338
1
0 1
1
0 1 35 46
391
end_operator
begin_operator
goto p290 p342
1
0 1
1
0 1 35 47
391
end_operator
begin_operator
goto p290 p365
1
0 1
1
0 1 35 53
415
end_operator
begin_operator
goto p293 p0
1
0 1
1
0 1 36 0
2947
end_operator
begin_operator
goto p293 p241
1
0 1
1
0 1 36 27
391
end_operator
begin_operator
goto p293 p244
1
0 1
1
0 1 36 28
309
end_operator
begin_operator
goto p293 p270
1
0 1
1
0 1 36 32
309
end_operator
begin_operator
goto p293 p290
1
0 1
1
0 1 36 35
415
end_operator
begin_operator
goto p293 p320
1
0 1
1
0 1 36 43
309
end_operator
begin_operator
goto p293 p342
1
0 1
1
0 1 36 47
309
end_operator
begin_operator
goto p293 p369
1
0 1
1
0 1 36 54
437
end_operator
begin_operator
goto p293 p393
1
0 1
1
0 1 36 63
553
end_operator
begin_operator
goto p298 p0
1
0 1
1
0 1 37 0
3529
end_operator
begin_operator
goto p298 p198
1
0 1
1
0 1 37 18
553
end_operator
begin_operator
goto p298 p222
1
0 1
1
0 1 37 24
437
end_operator
begin_operator
goto p298 p270
1
0 1
1
0 1 37 32
437
end_operator
begin_operator
goto p298 p272
1
0 1
1
0 1 37 33
196
end_operator
begin_operator
goto p298 p320
1
0 1
1
0 1 37 43
437
end_operator
begin_operator
goto p298 p347
1
0 1
1
0 1 37 48
309
end_operator
begin_operator
goto p298 p349
1
0 1
1
0 1 37 49
309
end_operator
begin_operator
goto p298 p371
1
0 1
1
0 1 37 55
505
end_operator
begin_operator
goto p301 p0
1
0 1
1
0 1 38 0
1682
end_operator
begin_operator
goto p301 p201
1
0 1
1
0 1 38 19
553
end_operator
begin_operator
goto p301 p252
1
0 1
1
0 1 38 29
309
end_operator
begin_operator
goto p301 p254
1
0 1
1
0 1 38 30
505
end_operator
begin_operator
goto p301 p304
1
0 1
1
0 1 38 39
415
end_operator
begin_operator
goto p301 p327
1
0 1
1
0 1 38 44
196
end_operator
begin_operator
goto p301 p351
1
0 1
1
0 1 38 50
277
end_operator
begin_operator
goto p301 p377
1
0 1
1
0 1 38 56
437
end_operator
begin_operator
goto p301 p379
1
0 1
1
0 1 38 57
587
end_operator
begin_operator
goto p304 p0
1
0 1
1
0 1 39 0
1749
end_operator
begin_operator
goto p304 p230
1
0 1
1
0 1 39 25
437
end_operator
begin_operator
goto p304 p252
1
0 1
1
0 1 39 29
391
end_operator
begin_operator
goto p304 p254
1
0 1
1
0 1 39 30
277
end_operator
begin_operator
goto p304 p301
1
0 1
1
0 1 39 38
415
end_operator
begin_operator
goto p304 p327
1
0 1
1
0 1 39 44
309
end_operator
begin_operator
goto p304 p332
1
0 1
1
0 1 39 45
437
end_operator
begin_operator
goto p304 p355
1
0 1
1
0 1 39 51
309
end_operator
begin_operator
goto p304 p379
1
0 1
1
0 1 39 57
415
end_operator
begin_operator
goto p309 p0
1
0 1
1
0 1 40 0
2101
end_operator
begin_operator
goto p309 p236
1
0 1
1
0 1 40 26
505
end_operator
begin_operator
goto p309 p260
1
0 1
1
0 1 40 31
309
end_operator
begin_operator
goto p309 p282
1
0 1
1
0 1 40 34
309
end_operator
begin_operator
goto p309 p312
1
0 1
1
0 1 40 41
415
end_operator
begin_operator
goto p309 p332
1
0 1
1
0 1 40 45
309
end_operator
begin_operator
goto p309 p360
1
0 1
1
0 1 40 52
309
end_operator
begin_operator
goto p309 p383
1
0 1
1
0 1 40 59
437
end_operator
begin_operator
goto p309 p386
1
0 1
1
0 1 40 60
505
end_operator
begin_operator
goto p312 p0
1
0 1
1
0 1 41 0
2347
end_operator
begin_operator
goto p312 p260
1
0 1
1
0 1 41 31
391
end_operator
begin_operator
goto p312 p290
1
0 1
1
0 1 41 35
437
end_operator
begin_operator
goto p312 p309
1
0 1
1
0 1 41 40
415
end_operator
begin_operator
goto p312 p314
1
0 1
1
0 1 41 42
277
end_operator
begin_operator
goto p312 p338
1
0 1
1
0 1 41 46
196
end_operator
begin_operator
goto p312 p360
1
0 1
1
0 1 41 52
391
end_operator
begin_operator
goto p312 p386
1
0 1
1
0 1 41 60
437
end_operator
begin_operator
goto p312 p388
1
0 1
1
0 1 41 61
437
end_operator
begin_operator
goto p314 p0
1
0 1
1
0 1 42 0
2574
end_operator
begin_operator
goto p314 p241
1
0 1
1
0 1 42 27
505
end_operator
begin_operator
goto p314 p290
1
0 1
1
0 1 42 35
196
end_operator
begin_operator
goto p314 p312
1
0 1
1
0 1 42 41
277
end_operator
begin_operator
goto p314 p338
1
0 1
1
0 1 42 46
196
end_operator
begin_operator
goto p314 p342
1
0 1
1
0 1 42 47
437
end_operator
begin_operator
goto p314 p365
1
0 1
1
0 1 42 53
309
end_operator
begin_operator
goto p314 p388
1
0 1
1
0 1 42 61
437
end_operator
begin_operator
goto p314 p391
1
0 1
1
0 1 42 62
505
end_operator
begin_operator
goto p320 p0
1
0 1
1
0 1 43 0
3256
end_operator
begin_operator
goto p320 p244
1
0 1
1
0 1 43 28
437
end_operator
begin_operator
goto p320 p270
1
0 1
1
0 1 43 32
277
end_operator
begin_operator
goto p320 p272
1
0 1
1
0 1 43 33
391
end_operator
begin_operator
goto p320 p293
1
0 1
1
0 1 43 36
309
end_operator
begin_operator
goto p320 p298
1
0 1
1
0 1 43 37
437
end_operator
begin_operator
goto p320 p347
1
0 1
1
0 1 43 48
309
end_operator
begin_operator
goto p320 p369
1
0 1
1
0 1 43 54
309
end_operator
begin_operator
goto p320 p371
1
0 1
1
0 1 43 55
309
end_operator
begin_operator
goto p327 p0
1
0 1
1
0 1 44 0
1842
end_operator
begin_operator
goto p327 p252
1
0 1
1
0 1 44 29
415
end_operator
begin_operator
goto p327 p254
1
0 1
1
0 1 44 30
505
end_operator
begin_operator
goto p327 p301
1
0 1
1
0 1 44 38
196
end_operator
begin_operator
goto p327 p304
1
0 1
1
0 1 44 39
309
end_operator
begin_operator
goto p327 p351
1
0 1
1
0 1 44 50
196
end_operator
begin_operator
goto p327 p355
1
0 1
1
0 1 44 51
437
end_operator
begin_operator
goto p327 p377
1
0 1
1
0 1 44 56
277
end_operator
begin_operator
goto p327 p379
1
0 1
1
0 1 44 57
391
end_operator
begin_operator
goto p332 p0
1
0 1
1
0 1 45 0
2051
end_operator
begin_operator
goto p332 p282
1
0 1
1
0 1 45 34
277
end_operator
begin_operator
goto p332 p304
1
0 1
1
0 1 45 39
437
end_operator
begin_operator
goto p332 p309
1
0 1
1
0 1 45 40
309
end_operator
begin_operator
goto p332 p355
1
0 1
1
0 1 45 51
309
end_operator
begin_operator
goto p332 p360
1
0 1
1
0 1 45 52
437
end_operator
begin_operator
goto p332 p379
1
0 1
1
0 1 45 57
505
end_operator
begin_operator
goto p332 p381
1
0 1
1
0 1 45 58
309
end_operator
begin_operator
goto p332 p383
1
0 1
1
0 1 45 59
309
end_operator
begin_operator
goto p338 p0
1
0 1
1
0 1 46 0
2542
end_operator
begin_operator
goto p338 p290
1
0 1
1
0 1 46 35
391
end_operator
begin_operator
goto p338 p312
1
0 1
1
0 1 46 41
196
end_operator
begin_operator
goto p338 p314
1
0 1
1
0 1 46 42
196
end_operator
begin_operator
goto p338 p360
1
0 1
1
0 1 46 52
437
end_operator
begin_operator
goto p338 p365
1
0 1
1
0 1 46 53
309
end_operator
begin_operator
goto p338 p386
1
0 1
1
0 1 46 60
391
end_operator
begin_operator
goto p338 p388
1
0 1
1
0 1 46 61
277
end_operator
begin_operator
goto p338 p391
1
0 1
1
0 1 46 62
505
end_operator
begin_operator
goto p342 p0
1
0 1
1
0 1 47 0
2997
end_operator
begin_operator
goto p342 p290
1
0 1
1
0 1 47 35
391
end_operator
begin_operator
goto p342 p293
1
0 1
1
0 1 47 36
309
end_operator
begin_operator
goto p342 p314
1
0 1
1
0 1 47 42
437
end_operator
begin_operator
goto p342 p320
1
0 1
1
0 1 47 43
437
end_operator
begin_operator
goto p342 p365
1
0 1
1
0 1 47 53
309
end_operator
begin_operator
goto p342 p369
1
0 1
1
0 1 47 54
309
end_operator
begin_operator
goto p342 p391
1
0 1
1
0 1 47 62
309
end_operator
begin_operator
goto p342 p393
1
0 1
1
0 1 47 63
309
end_operator
begin_operator
goto p347 p0
1
0 1
1
0 1 48 0
3565
end_operator
begin_operator
goto p347 p272
1
0 1
1
0 1 48 33
415
end_operator
begin_operator
goto p347 p298
1
0 1
1
0 1 48 37
309
end_operator
begin_operator
goto p347 p320
1
0 1
1
0 1 48 43
309
end_operator
begin_operator
goto p347 p349
1
0 1
1
0 1 48 49
277
end_operator
begin_operator
goto p347 p369
1
0 1
1
0 1 48 54
437
end_operator
begin_operator
goto p347 p371
1
0 1
1
0 1 48 55
196
end_operator
begin_operator
goto p347 p398
1
0 1
1
0 1 48 64
309
end_operator
begin_operator
goto p347 p421
1
0 1
1
0 1 48 65
437
end_operator
begin_operator
goto p349 p0
1
0 1
1
0 1 49 0
3792
end_operator
begin_operator
goto p349 p270
1
0 1
1
0 1 49 32
700
end_operator
begin_operator
goto p349 p272
1
0 1
1
0 1 49 33
505
end_operator
begin_operator
goto p349 p298
1
0 1
1
0 1 49 37
309
end_operator
begin_operator
goto p349 p320
1
0 1
1
0 1 49 43
576
end_operator
begin_operator
goto p349 p347
1
0 1
1
0 1 49 48
277
end_operator
begin_operator
goto p349 p371
1
0 1
1
0 1 49 55
437
end_operator
begin_operator
goto p349 p398
1
0 1
1
0 1 49 64
309
end_operator
begin_operator
goto p349 p421
1
0 1
1
0 1 49 65
587
end_operator
begin_operator
goto p351 p0
1
0 1
1
0 1 50 0
1958
end_operator
begin_operator
goto p351 p252
1
0 1
1
0 1 50 29
576
end_operator
begin_operator
goto p351 p254
1
0 1
1
0 1 50 30
700
end_operator
begin_operator
goto p351 p301
1
0 1
1
0 1 50 38
277
end_operator
begin_operator
goto p351 p304
1
0 1
1
0 1 50 39
505
end_operator
begin_operator
goto p351 p327
1
0 1
1
0 1 50 44
196
end_operator
begin_operator
goto p351 p355
1
0 1
1
0 1 50 51
553
end_operator
begin_operator
goto p351 p377
1
0 1
1
0 1 50 56
196
end_operator
begin_operator
goto p351 p379
1
0 1
1
0 1 50 57
437
end_operator
begin_operator
goto p355 p0
1
0 1
1
0 1 51 0
2058
end_operator
begin_operator
goto p355 p282
1
0 1
1
0 1 51 34
505
end_operator
begin_operator
goto p355 p304
1
0 1
1
0 1 51 39
309
end_operator
begin_operator
goto p355 p327
1
0 1
1
0 1 51 44
437
end_operator
begin_operator
goto p355 p332
1
0 1
1
0 1 51 45
309
end_operator
begin_operator
goto p355 p377
1
0 1
1
0 1 51 56
437
end_operator
begin_operator
goto p355 p379
1
0 1
1
0 1 51 57
196
end_operator
begin_operator
goto p355 p381
1
0 1
1
0 1 51 58
196
end_operator
begin_operator
goto p355 p383
1
0 1
1
0 1 51 59
437
end_operator
begin_operator
goto p360 p0
1
0 1
1
0 1 52 0
2410
end_operator
begin_operator
goto p360 p260
1
0 1
1
0 1 52 31
553
end_operator
begin_operator
goto p360 p309
1
0 1
1
0 1 52 40
309
end_operator
begin_operator
goto p360 p312
1
0 1
1
0 1 52 41
391
end_operator
begin_operator
goto p360 p332
1
0 1
1
0 1 52 45
437
end_operator
begin_operator
goto p360 p338
1
0 1
1
0 1 52 46
437
end_operator
begin_operator
goto p360 p383
1
0 1
1
0 1 52 59
309
end_operator
begin_operator
goto p360 p386
1
0 1
1
0 1 52 60
196
end_operator
begin_operator
goto p360 p388
1
0 1
1
0 1 52 61
437
end_operator
begin_operator
goto p365 p0
1
0 1
1
0 1 53 0
2851
end_operator
begin_operator
goto p365 p290
1
0 1
1
0 1 53 35
415
end_operator
begin_operator
goto p365 p312
1
0 1
1
0 1 53 41
505
end_operator
begin_operator
goto p365 p314
1
0 1
1
0 1 53 42
309
end_operator
begin_operator
goto p365 p338
1
0 1
1
0 1 53 46
309
end_operator
begin_operator
goto p365 p342
1
0 1
1
0 1 53 47
309
end_operator
begin_operator
goto p365 p388
1
0 1
1
0 1 53 61
309
end_operator
begin_operator
goto p365 p391
1
0 1
1
0 1 53 62
196
end_operator
begin_operator
goto p365 p393
1
0 1
1
0 1 53 63
437
end_operator
begin_operator
goto p369 p0
1
0 1
1
0 1 54 0
3306
end_operator
begin_operator
goto p369 p293
1
0 1
1
0 1 54 36
437
end_operator
begin_operator
goto p369 p320
1
0 1
1
0 1 54 43
309
end_operator
begin_operator
goto p369 p342
1
0 1
1
0 1 54 47
309
end_operator
begin_operator
goto p369 p347
1
0 1
1
0 1 54 48
437
end_operator
begin_operator
goto p369 p371
1
0 1
1
0 1 54 55
277
end_operator
begin_operator
goto p369 p391
1
0 1
1
0 1 54 62
437
end_operator
begin_operator
goto p369 p393
1
0 1
1
0 1 54 63
196
end_operator
begin_operator
goto p369 p421
1
0 1
1
0 1 54 65
391
end_operator
begin_operator
goto p371 p0
1
0 1
1
0 1 55 0
3533
end_operator
begin_operator
goto p371 p298
1
0 1
1
0 1 55 37
505
end_operator
begin_operator
goto p371 p320
1
0 1
1
0 1 55 43
309
end_operator
begin_operator
goto p371 p347
1
0 1
1
0 1 55 48
196
end_operator
begin_operator
goto p371 p349
1
0 1
1
0 1 55 49
437
end_operator
begin_operator
goto p371 p369
1
0 1
1
0 1 55 54
277
end_operator
begin_operator
goto p371 p393
1
0 1
1
0 1 55 63
437
end_operator
begin_operator
goto p371 p398
1
0 1
1
0 1 55 64
309
end_operator
begin_operator
goto p371 p421
1
0 1
1
0 1 55 65
277
end_operator
begin_operator
goto p377 p0
1
0 1
1
0 1 56 0
2119
end_operator
begin_operator
goto p377 p252
1
0 1
1
0 1 56 29
691
end_operator
begin_operator
goto p377 p301
1
0 1
1
0 1 56 38
437
end_operator
begin_operator
goto p377 p304
1
0 1
1
0 1 56 39
505
end_operator
begin_operator
goto p377 p327
1
0 1
1
0 1 56 44
277
end_operator
begin_operator
goto p377 p351
1
0 1
1
0 1 56 50
196
end_operator
begin_operator
goto p377 p355
1
0 1
1
0 1 56 51
437
end_operator
begin_operator
goto p377 p379
1
0 1
1
0 1 56 57
277
end_operator
begin_operator
goto p377 p381
1
0 1
1
0 1 56 58
553
end_operator
begin_operator
goto p379 p0
1
0 1
1
0 1 57 0
2164
end_operator
begin_operator
goto p379 p304
1
0 1
1
0 1 57 39
415
end_operator
begin_operator
goto p379 p327
1
0 1
1
0 1 57 44
391
end_operator
begin_operator
goto p379 p332
1
0 1
1
0 1 57 45
505
end_operator
begin_operator
goto p379 p351
1
0 1
1
0 1 57 50
437
end_operator
begin_operator
goto p379 p355
1
0 1
1
0 1 57 51
196
end_operator
begin_operator
goto p379 p377
1
0 1
1
0 1 57 56
277
end_operator
begin_operator
goto p379 p381
1
0 1
1
0 1 57 58
277
end_operator
begin_operator
goto p379 p383
1
0 1
1
0 1 57 59
553
end_operator
begin_operator
goto p381 p0
1
0 1
1
0 1 58 0
2239
end_operator
begin_operator
goto p381 p282
1
0 1
1
0 1 58 34
576
end_operator
begin_operator
goto p381 p304
1
0 1
1
0 1 58 39
505
end_operator
begin_operator
goto p381 p332
1
0 1
1
0 1 58 45
309
end_operator
begin_operator
goto p381 p355
1
0 1
1
0 1 58 51
196
end_operator
begin_operator
goto p381 p360
1
0 1
1
0 1 58 52
576
end_operator
begin_operator
goto p381 p377
1
0 1
1
0 1 58 56
553
end_operator
begin_operator
goto p381 p379
1
0 1
1
0 1 58 57
277
end_operator
begin_operator
goto p381 p383
1
0 1
1
0 1 58 59
277
end_operator
begin_operator
goto p383 p0
1
0 1
1
0 1 59 0
2360
end_operator
begin_operator
goto p383 p282
1
0 1
1
0 1 59 34
576
end_operator
begin_operator
goto p383 p309
1
0 1
1
0 1 59 40
437
end_operator
begin_operator
goto p383 p332
1
0 1
1
0 1 59 45
309
end_operator
begin_operator
goto p383 p355
1
0 1
1
0 1 59 51
437
end_operator
begin_operator
goto p383 p360
1
0 1
1
0 1 59 52
309
end_operator
begin_operator
goto p383 p379
1
0 1
1
0 1 59 57
553
end_operator
begin_operator
goto p383 p381
1
0 1
1
0 1 59 58
277
end_operator
begin_operator
goto p383 p386
1
0 1
1
0 1 59 60
415
end_operator
begin_operator
goto p386 p0
1
0 1
1
0 1 60 0
2606
end_operator
begin_operator
goto p386 p309
1
0 1
1
0 1 60 40
505
end_operator
begin_operator
goto p386 p312
1
0 1
1
0 1 60 41
437
end_operator
begin_operator
goto p386 p314
1
0 1
1
0 1 60 42
587
end_operator
begin_operator
goto p386 p338
1
0 1
1
0 1 60 46
391
end_operator
begin_operator
goto p386 p360
1
0 1
1
0 1 60 52
196
end_operator
begin_operator
goto p386 p365
1
0 1
1
0 1 60 53
576
end_operator
begin_operator
goto p386 p383
1
0 1
1
0 1 60 59
415
end_operator
begin_operator
goto p386 p388
1
0 1
1
0 1 60 61
277
end_operator
begin_operator
goto p388 p0
1
0 1
1
0 1 61 0
2769
end_operator
begin_operator
goto p388 p290
1
0 1
1
0 1 61 35
618
end_operator
begin_operator
goto p388 p312
1
0 1
1
0 1 61 41
437
end_operator
begin_operator
goto p388 p314
1
0 1
1
0 1 61 42
437
end_operator
begin_operator
goto p388 p338
1
0 1
1
0 1 61 46
277
end_operator
begin_operator
goto p388 p360
1
0 1
1
0 1 61 52
437
end_operator
begin_operator
goto p388 p365
1
0 1
1
0 1 61 53
309
end_operator
begin_operator
goto p388 p386
1
0 1
1
0 1 61 60
277
end_operator
begin_operator
goto p388 p391
1
0 1
1
0 1 61 62
415
end_operator
begin_operator
goto p391 p0
1
0 1
1
0 1 62 0
3047
end_operator
begin_operator
goto p391 p290
1
0 1
1
0 1 62 35
576
end_operator
begin_operator
goto p391 p314
1
0 1
1
0 1 62 42
505
end_operator
begin_operator
goto p391 p338
1
0 1
1
0 1 62 46
505
end_operator
begin_operator
goto p391 p342
1
0 1
1
0 1 62 47
309
end_operator
begin_operator
goto p391 p365
1
0 1
1
0 1 62 53
196
end_operator
begin_operator
goto p391 p369
1
0 1
1
0 1 62 54
437
end_operator
begin_operator
goto p391 p388
1
0 1
1
0 1 62 61
415
end_operator
begin_operator
goto p391 p393
1
0 1
1
0 1 62 63
277
end_operator
begin_operator
goto p393 p0
1
0 1
1
0 1 63 0
3274
end_operator
begin_operator
goto p393 p293
1
0 1
1
0 1 63 36
553
end_operator
begin_operator
goto p393 p320
1
0 1
1
0 1 63 43
505
end_operator
begin_operator
goto p393 p342
1
0 1
1
0 1 63 47
309
end_operator
begin_operator
goto p393 p365
1
0 1
1
0 1 63 53
437
end_operator
begin_operator
goto p393 p369
1
0 1
1
0 1 63 54
196
end_operator
begin_operator
goto p393 p371
1
0 1
1
0 1 63 55
437
end_operator
begin_operator
goto p393 p391
1
0 1
1
0 1 63 62
277
end_operator
begin_operator
goto p393 p421
1
0 1
1
0 1 63 65
437
end_operator
begin_operator
goto p398 p0
1
0 1
1
0 1 64 0
3842
end_operator
begin_operator
goto p398 p298
1
0 1
1
0 1 64 37
553
end_operator
begin_operator
goto p398 p320
1
0 1
1
0 1 64 43
587
end_operator
begin_operator
goto p398 p347
1
0 1
1
0 1 64 48
309
end_operator
begin_operator
goto p398 p349
1
0 1
1
0 1 64 49
309
end_operator
begin_operator
goto p398 p369
1
0 1
1
0 1 64 54
576
end_operator
begin_operator
goto p398 p371
1
0 1
1
0 1 64 55
309
end_operator
begin_operator
goto p398 p393
1
0 1
1
0 1 64 63
691
end_operator
begin_operator
goto p398 p421
1
0 1
1
0 1 64 65
309
end_operator
begin_operator
goto p421 p0
1
0 1
1
0 1 65 0
3697
end_operator
begin_operator
goto p421 p320
1
0 1
1
0 1 65 43
576
end_operator
begin_operator
goto p421 p342
1
0 1
1
0 1 65 47
700
end_operator
begin_operator
goto p421 p347
1
0 1
1
0 1 65 48
437
end_operator
begin_operator
goto p421 p349
1
0 1
1
0 1 65 49
587
end_operator
begin_operator
goto p421 p369
1
0 1
1
0 1 65 54
391
end_operator
begin_operator
goto p421 p371
1
0 1
1
0 1 65 55
277
end_operator
begin_operator
goto p421 p393
1
0 1
1
0 1 65 63
437
end_operator
begin_operator
goto p421 p398
1
0 1
1
0 1 65 64
309
end_operator
begin_operator
goto p48 p0
1
0 1
1
0 1 66 0
3203
end_operator
begin_operator
goto p48 p121
1
0 1
1
0 1 66 3
505
end_operator
begin_operator
goto p48 p144
1
0 1
1
0 1 66 9
782
end_operator
begin_operator
goto p48 p148
1
0 1
1
0 1 66 10
553
end_operator
begin_operator
goto p48 p171
1
0 1
1
0 1 66 15
746
end_operator
begin_operator
goto p48 p71
1
0 1
1
0 1 66 70
309
end_operator
begin_operator
goto p48 p94
1
0 1
1
0 1 66 76
618
end_operator
begin_operator
goto p48 p97
1
0 1
1
0 1 66 77
309
end_operator
begin_operator
goto p48 p99
1
0 1
1
0 1 66 78
309
end_operator
begin_operator
goto p57 p0
1
0 1
1
0 1 67 0
1013
end_operator
begin_operator
goto p57 p130
1
0 1
1
0 1 67 4
505
end_operator
begin_operator
goto p57 p133
1
0 1
1
0 1 67 5
437
end_operator
begin_operator
goto p57 p135
1
0 1
1
0 1 67 6
587
end_operator
begin_operator
goto p57 p154
1
0 1
1
0 1 67 13
700
end_operator
begin_operator
goto p57 p157
1
0 1
1
0 1 67 14
553
end_operator
begin_operator
goto p57 p80
1
0 1
1
0 1 67 72
309
end_operator
begin_operator
goto p57 p83
1
0 1
1
0 1 67 73
196
end_operator
begin_operator
goto p57 p87
1
0 1
1
0 1 67 74
714
end_operator
begin_operator
goto p63 p0
1
0 1
1
0 1 68 0
1842
end_operator
begin_operator
goto p63 p117
1
0 1
1
0 1 68 2
618
end_operator
begin_operator
goto p63 p135
1
0 1
1
0 1 68 6
587
end_operator
begin_operator
goto p63 p137
1
0 1
1
0 1 68 7
437
end_operator
begin_operator
goto p63 p140
1
0 1
1
0 1 68 8
505
end_operator
begin_operator
goto p63 p66
1
0 1
1
0 1 68 69
415
end_operator
begin_operator
goto p63 p83
1
0 1
1
0 1 68 73
714
end_operator
begin_operator
goto p63 p87
1
0 1
1
0 1 68 74
196
end_operator
begin_operator
goto p63 p89
1
0 1
1
0 1 68 75
196
end_operator
begin_operator
goto p66 p0
1
0 1
1
0 1 69 0
2257
end_operator
begin_operator
goto p66 p117
1
0 1
1
0 1 69 2
309
end_operator
begin_operator
goto p66 p140
1
0 1
1
0 1 69 8
437
end_operator
begin_operator
goto p66 p144
1
0 1
1
0 1 69 9
587
end_operator
begin_operator
goto p66 p191
1
0 1
1
0 1 69 17
691
end_operator
begin_operator
goto p66 p63
1
0 1
1
0 1 69 68
415
end_operator
begin_operator
goto p66 p87
1
0 1
1
0 1 69 74
576
end_operator
begin_operator
goto p66 p89
1
0 1
1
0 1 69 75
309
end_operator
begin_operator
goto p66 p94
1
0 1
1
0 1 69 76
437
end_operator
begin_operator
goto p71 p0
1
0 1
1
0 1 70 0
2949
end_operator
begin_operator
goto p71 p121
1
0 1
1
0 1 70 3
277
end_operator
begin_operator
goto p71 p144
1
0 1
1
0 1 70 9
505
end_operator
begin_operator
goto p71 p148
1
0 1
1
0 1 70 10
505
end_operator
begin_operator
goto p71 p171
1
0 1
1
0 1 70 15
553
end_operator
begin_operator
goto p71 p48
1
0 1
1
0 1 70 66
309
end_operator
begin_operator
goto p71 p94
1
0 1
1
0 1 70 76
309
end_operator
begin_operator
goto p71 p97
1
0 1
1
0 1 70 77
196
end_operator
begin_operator
goto p71 p99
1
0 1
1
0 1 70 78
437
end_operator
begin_operator
goto p77 p0
1
0 1
1
0 1 71 0
505
end_operator
begin_operator
goto p77 p101
1
0 1
1
0 1 71 1
196
end_operator
begin_operator
goto p77 p130
1
0 1
1
0 1 71 4
505
end_operator
begin_operator
goto p77 p151
1
0 1
1
0 1 71 11
437
end_operator
begin_operator
goto p77 p152
1
0 1
1
0 1 71 12
415
end_operator
begin_operator
goto p77 p154
1
0 1
1
0 1 71 13
505
end_operator
begin_operator
goto p77 p203
1
0 1
1
0 1 71 20
714
end_operator
begin_operator
goto p77 p80
1
0 1
1
0 1 71 72
415
end_operator
begin_operator
goto p80 p0
1
0 1
1
0 1 72 0
814
end_operator
begin_operator
goto p80 p101
1
0 1
1
0 1 72 1
576
end_operator
begin_operator
goto p80 p130
1
0 1
1
0 1 72 4
277
end_operator
begin_operator
goto p80 p133
1
0 1
1
0 1 72 5
505
end_operator
begin_operator
goto p80 p154
1
0 1
1
0 1 72 13
437
end_operator
begin_operator
goto p80 p157
1
0 1
1
0 1 72 14
505
end_operator
begin_operator
goto p80 p57
1
0 1
1
0 1 72 67
309
end_operator
begin_operator
goto p80 p77
1
0 1
1
0 1 72 71
415
end_operator
begin_operator
goto p80 p83
1
0 1
1
0 1 72 73
415
end_operator
begin_operator
goto p83 p0
1
0 1
1
0 1 73 0
1184
end_operator
begin_operator
goto p83 p130
1
0 1
1
0 1 73 4
505
end_operator
begin_operator
goto p83 p133
1
0 1
1
0 1 73 5
277
end_operator
begin_operator
goto p83 p135
1
0 1
1
0 1 73 6
391
end_operator
begin_operator
goto p83 p137
1
0 1
1
0 1 73 7
618
end_operator
begin_operator
goto p83 p157
1
0 1
1
0 1 73 14
437
end_operator
begin_operator
goto p83 p57
1
0 1
1
0 1 73 67
196
end_operator
begin_operator
goto p83 p80
1
0 1
1
0 1 73 72
415
end_operator
begin_operator
goto p83 p87
1
0 1
1
0 1 73 74
553
end_operator
begin_operator
goto p87 p0
1
0 1
1
0 1 74 0
1727
end_operator
begin_operator
goto p87 p133
1
0 1
1
0 1 74 5
618
end_operator
begin_operator
goto p87 p135
1
0 1
1
0 1 74 6
391
end_operator
begin_operator
goto p87 p137
1
0 1
1
0 1 74 7
277
end_operator
begin_operator
goto p87 p140
1
0 1
1
0 1 74 8
505
end_operator
begin_operator
goto p87 p63
1
0 1
1
0 1 74 68
196
end_operator
begin_operator
goto p87 p66
1
0 1
1
0 1 74 69
576
end_operator
begin_operator
goto p87 p83
1
0 1
1
0 1 74 73
553
end_operator
begin_operator
goto p87 p89
1
0 1
1
0 1 74 75
277
end_operator
begin_operator
goto p89 p0
1
0 1
1
0 1 75 0
2003
end_operator
begin_operator
goto p89 p117
1
0 1
1
0 1 75 2
437
end_operator
begin_operator
goto p89 p135
1
0 1
1
0 1 75 6
618
end_operator
begin_operator
goto p89 p137
1
0 1
1
0 1 75 7
391
end_operator
begin_operator
goto p89 p140
1
0 1
1
0 1 75 8
309
end_operator
begin_operator
goto p89 p191
1
0 1
1
0 1 75 17
618
end_operator
begin_operator
goto p89 p63
1
0 1
1
0 1 75 68
196
end_operator
begin_operator
goto p89 p66
1
0 1
1
0 1 75 69
309
end_operator
begin_operator
goto p89 p87
1
0 1
1
0 1 75 74
277
end_operator
begin_operator
goto p94 p0
1
0 1
1
0 1 76 0
2695
end_operator
begin_operator
goto p94 p117
1
0 1
1
0 1 76 2
309
end_operator
begin_operator
goto p94 p121
1
0 1
1
0 1 76 3
309
end_operator
begin_operator
goto p94 p144
1
0 1
1
0 1 76 9
277
end_operator
begin_operator
goto p94 p171
1
0 1
1
0 1 76 15
505
end_operator
begin_operator
goto p94 p48
1
0 1
1
0 1 76 66
618
end_operator
begin_operator
goto p94 p66
1
0 1
1
0 1 76 69
437
end_operator
begin_operator
goto p94 p71
1
0 1
1
0 1 76 70
309
end_operator
begin_operator
goto p94 p97
1
0 1
1
0 1 76 77
415
end_operator
begin_operator
goto p97 p0
1
0 1
1
0 1 77 0
3109
end_operator
begin_operator
goto p97 p121
1
0 1
1
0 1 77 3
196
end_operator
begin_operator
goto p97 p144
1
0 1
1
0 1 77 9
505
end_operator
begin_operator
goto p97 p148
1
0 1
1
0 1 77 10
309
end_operator
begin_operator
goto p97 p171
1
0 1
1
0 1 77 15
437
end_operator
begin_operator
goto p97 p48
1
0 1
1
0 1 77 66
309
end_operator
begin_operator
goto p97 p71
1
0 1
1
0 1 77 70
196
end_operator
begin_operator
goto p97 p94
1
0 1
1
0 1 77 76
415
end_operator
begin_operator
goto p97 p99
1
0 1
1
0 1 77 78
277
end_operator
begin_operator
goto p99 p0
1
0 1
1
0 1 78 0
3386
end_operator
begin_operator
goto p99 p121
1
0 1
1
0 1 78 3
437
end_operator
begin_operator
goto p99 p148
1
0 1
1
0 1 78 10
309
end_operator
begin_operator
goto p99 p171
1
0 1
1
0 1 78 15
587
end_operator
begin_operator
goto p99 p198
1
0 1
1
0 1 78 18
576
end_operator
begin_operator
goto p99 p48
1
0 1
1
0 1 78 66
309
end_operator
begin_operator
goto p99 p71
1
0 1
1
0 1 78 70
437
end_operator
begin_operator
goto p99 p94
1
0 1
1
0 1 78 76
691
end_operator
begin_operator
goto p99 p97
1
0 1
1
0 1 78 77
277
end_operator
begin_operator
observe p101
2
1 1
0 1
1
0 154 -1 0
922
end_operator
begin_operator
observe p117
2
1 2
0 1
1
0 152 -1 0
922
end_operator
begin_operator
observe p121
2
1 3
0 1
1
0 150 -1 0
922
end_operator
begin_operator
observe p130
2
1 4
0 1
1
0 148 -1 0
922
end_operator
begin_operator
observe p133
2
1 5
0 1
1
0 146 -1 0
922
end_operator
begin_operator
observe p135
2
1 6
0 1
1
0 144 -1 0
922
end_operator
begin_operator
observe p137
2
1 7
0 1
1
0 142 -1 0
922
end_operator
begin_operator
observe p140
2
1 8
0 1
1
0 140 -1 0
922
end_operator
begin_operator
observe p144
2
1 9
0 1
1
0 138 -1 0
922
end_operator
begin_operator
observe p148
2
1 10
0 1
1
0 136 -1 0
922
end_operator
begin_operator
observe p151
2
1 11
0 1
1
0 134 -1 0
922
end_operator
begin_operator
observe p152
2
1 12
0 1
1
0 132 -1 0
922
end_operator
begin_operator
observe p154
2
1 13
0 1
1
0 130 -1 0
922
end_operator
begin_operator
observe p157
2
1 14
0 1
1
0 128 -1 0
922
end_operator
begin_operator
observe p171
2
1 15
0 1
1
0 126 -1 0
922
end_operator
begin_operator
observe p191
2
1 17
0 1
1
0 124 -1 0
922
end_operator
begin_operator
observe p198
2
1 18
0 1
1
0 122 -1 0
922
end_operator
begin_operator
observe p201
2
1 19
0 1
1
0 120 -1 0
922
end_operator
begin_operator
observe p203
2
1 20
0 1
1
0 118 -1 0
922
end_operator
begin_operator
observe p209
2
1 21
0 1
1
0 116 -1 0
922
end_operator
begin_operator
observe p212
2
1 22
0 1
1
0 114 -1 0
922
end_operator
begin_operator
observe p214
2
1 23
0 1
1
0 112 -1 0
922
end_operator
begin_operator
observe p222
2
1 24
0 1
1
0 110 -1 0
922
end_operator
begin_operator
observe p230
2
1 25
0 1
1
0 108 -1 0
922
end_operator
begin_operator
observe p236
2
1 26
0 1
1
0 106 -1 0
922
end_operator
begin_operator
observe p241
2
1 27
0 1
1
0 104 -1 0
922
end_operator
begin_operator
observe p244
2
1 28
0 1
1
0 102 -1 0
922
end_operator
begin_operator
observe p252
2
1 29
0 1
1
0 100 -1 0
922
end_operator
begin_operator
observe p254
2
1 30
0 1
1
0 98 -1 0
922
end_operator
begin_operator
observe p260
2
1 31
0 1
1
0 96 -1 0
922
end_operator
begin_operator
observe p270
2
1 32
0 1
1
0 94 -1 0
922
end_operator
begin_operator
observe p272
2
1 33
0 1
1
0 92 -1 0
922
end_operator
begin_operator
observe p282
2
1 34
0 1
1
0 90 -1 0
922
end_operator
begin_operator
observe p290
2
1 35
0 1
1
0 88 -1 0
922
end_operator
begin_operator
observe p293
2
1 36
0 1
1
0 86 -1 0
922
end_operator
begin_operator
observe p298
2
1 37
0 1
1
0 84 -1 0
922
end_operator
begin_operator
observe p301
2
1 38
0 1
1
0 82 -1 0
922
end_operator
begin_operator
observe p304
2
1 39
0 1
1
0 80 -1 0
922
end_operator
begin_operator
observe p309
2
1 40
0 1
1
0 78 -1 0
922
end_operator
begin_operator
observe p312
2
1 41
0 1
1
0 76 -1 0
922
end_operator
begin_operator
observe p314
2
1 42
0 1
1
0 74 -1 0
922
end_operator
begin_operator
observe p320
2
1 43
0 1
1
0 72 -1 0
922
end_operator
begin_operator
observe p327
2
1 44
0 1
1
0 70 -1 0
922
end_operator
begin_operator
observe p332
2
1 45
0 1
1
0 68 -1 0
922
end_operator
begin_operator
observe p338
2
1 46
0 1
1
0 66 -1 0
922
end_operator
begin_operator
observe p342
2
1 47
0 1
1
0 64 -1 0
922
end_operator
begin_operator
observe p347
2
1 48
0 1
1
0 62 -1 0
922
end_operator
begin_operator
observe p349
2
1 49
0 1
1
0 60 -1 0
922
end_operator
begin_operator
observe p351
2
1 50
0 1
1
0 58 -1 0
922
end_operator
begin_operator
observe p355
2
1 51
0 1
1
0 56 -1 0
922
end_operator
begin_operator
observe p360
2
1 52
0 1
1
0 54 -1 0
922
end_operator
begin_operator
observe p365
2
1 53
0 1
1
0 52 -1 0
922
end_operator
begin_operator
observe p369
2
1 54
0 1
1
0 50 -1 0
922
end_operator
begin_operator
observe p371
2
1 55
0 1
1
0 48 -1 0
922
end_operator
begin_operator
observe p377
2
1 56
0 1
1
0 46 -1 0
922
end_operator
begin_operator
observe p379
2
1 57
0 1
1
0 44 -1 0
922
end_operator
begin_operator
observe p381
2
1 58
0 1
1
0 42 -1 0
922
end_operator
begin_operator
observe p383
2
1 59
0 1
1
0 40 -1 0
922
end_operator
begin_operator
observe p386
2
1 60
0 1
1
0 38 -1 0
922
end_operator
begin_operator
observe p388
2
1 61
0 1
1
0 36 -1 0
922
end_operator
begin_operator
observe p391
2
1 62
0 1
1
0 34 -1 0
922
end_operator
begin_operator
observe p393
2
1 63
0 1
1
0 32 -1 0
922
end_operator
begin_operator
observe p398
2
1 64
0 1
1
0 30 -1 0
922
end_operator
begin_operator
observe p421
2
1 65
0 1
1
0 28 -1 0
922
end_operator
begin_operator
observe p48
2
1 66
0 1
1
0 26 -1 0
922
end_operator
begin_operator
observe p57
2
1 67
0 1
1
0 24 -1 0
922
end_operator
begin_operator
observe p63
2
1 68
0 1
1
0 22 -1 0
922
end_operator
begin_operator
observe p66
2
1 69
0 1
1
0 20 -1 0
922
end_operator
begin_operator
observe p71
2
1 70
0 1
1
0 18 -1 0
922
end_operator
begin_operator
observe p77
2
1 71
0 1
1
0 16 -1 0
922
end_operator
begin_operator
observe p80
2
1 72
0 1
1
0 14 -1 0
922
end_operator
begin_operator
observe p83
2
1 73
0 1
1
0 12 -1 0
922
end_operator
begin_operator
observe p87
2
1 74
0 1
1
0 10 -1 0
922
end_operator
begin_operator
observe p89
2
1 75
0 1
1
0 8 -1 0
922
end_operator
begin_operator
observe p94
2
1 76
0 1
1
0 6 -1 0
922
end_operator
begin_operator
observe p97
2
1 77
0 1
1
0 4 -1 0
922
end_operator
begin_operator
observe p99
2
1 78
0 1
1
0 2 -1 0
922
end_operator
0
