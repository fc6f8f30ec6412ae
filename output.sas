begin_version
3
end_version
begin_metric
1
end_metric
302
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
152
Atom at(p0)
Atom at(p10)
Atom at(p105)
Atom at(p106)
Atom at(p108)
Atom at(p11)
Atom at(p113)
Atom at(p115)
Atom at(p117)
Atom at(p121)
Atom at(p123)
Atom at(p13)
Atom at(p135)
Atom at(p136)
Atom at(p143)
Atom at(p147)
Atom at(p149)
Atom at(p15)
Atom at(p150)
Atom at(p153)
Atom at(p155)
Atom at(p158)
Atom at(p16)
Atom at(p169)
Atom at(p17)
Atom at(p173)
Atom at(p182)
Atom at(p187)
Atom at(p189)
Atom at(p19)
Atom at(p191)
Atom at(p194)
Atom at(p196)
Atom at(p199)
Atom at(p205)
Atom at(p21)
Atom at(p211)
Atom at(p213)
Atom at(p214)
Atom at(p216)
Atom at(p218)
Atom at(p22)
Atom at(p220)
Atom at(p222)
Atom at(p223)
Atom at(p226)
Atom at(p231)
Atom at(p233)
Atom at(p234)
Atom at(p236)
Atom at(p238)
Atom at(p24)
Atom at(p240)
Atom at(p243)
Atom at(p244)
Atom at(p246)
Atom at(p248)
Atom at(p249)
Atom at(p253)
Atom at(p255)
Atom at(p256)
Atom at(p262)
Atom at(p267)
Atom at(p273)
Atom at(p279)
Atom at(p283)
Atom at(p284)
Atom at(p288)
Atom at(p289)
Atom at(p293)
Atom at(p297)
Atom at(p299)
Atom at(p301)
Atom at(p303)
Atom at(p309)
Atom at(p31)
Atom at(p314)
Atom at(p319)
Atom at(p320)
Atom at(p323)
Atom at(p325)
Atom at(p333)
Atom at(p336)
Atom at(p338)
Atom at(p339)
Atom at(p34)
Atom at(p341)
Atom at(p342)
Atom at(p344)
Atom at(p346)
Atom at(p347)
Atom at(p349)
Atom at(p351)
Atom at(p353)
Atom at(p354)
Atom at(p357)
Atom at(p358)
Atom at(p360)
Atom at(p365)
Atom at(p368)
Atom at(p37)
Atom at(p370)
Atom at(p373)
Atom at(p375)
Atom at(p377)
Atom at(p380)
Atom at(p381)
Atom at(p386)
Atom at(p388)
Atom at(p389)
Atom at(p392)
Atom at(p394)
Atom at(p396)
Atom at(p397)
Atom at(p399)
Atom at(p400)
Atom at(p401)
Atom at(p403)
Atom at(p405)
Atom at(p407)
Atom at(p408)
Atom at(p410)
Atom at(p412)
Atom at(p414)
Atom at(p415)
Atom at(p416)
Atom at(p418)
Atom at(p420)
Atom at(p423)
Atom at(p424)
Atom at(p45)
Atom at(p48)
Atom at(p5)
Atom at(p61)
Atom at(p64)
Atom at(p66)
Atom at(p67)
Atom at(p68)
Atom at(p69)
Atom at(p7)
Atom at(p71)
Atom at(p72)
Atom at(p74)
Atom at(p8)
Atom at(p81)
Atom at(p84)
Atom at(p85)
Atom at(p88)
Atom at(p90)
Atom at(p95)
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
Atom observed(p95)
NegatedAtom observed(p95)
end_variable
begin_variable
var7
-1
2
Atom done(p95)
NegatedAtom done(p95)
end_variable
begin_variable
var8
-1
2
Atom observed(p90)
NegatedAtom observed(p90)
end_variable
begin_variable
var9
-1
2
Atom done(p90)
NegatedAtom done(p90)
end_variable
begin_variable
var10
-1
2
Atom observed(p88)
NegatedAtom observed(p88)
end_variable
begin_variable
var11
-1
2
Atom done(p88)
NegatedAtom done(p88)
end_variable
begin_variable
var12
-1
2
Atom observed(p85)
NegatedAtom observed(p85)
end_variable
begin_variable
var13
-1
2
Atom done(p85)
NegatedAtom done(p85)
end_variable
begin_variable
var14
-1
2
Atom observed(p84)
NegatedAtom observed(p84)
end_variable
begin_variable
var15
-1
2
Atom done(p84)
NegatedAtom done(p84)
end_variable
begin_variable
var16
-1
2
Atom observed(p81)
NegatedAtom observed(p81)
end_variable
begin_variable
var17
-1
2
Atom done(p81)
NegatedAtom done(p81)
end_variable
begin_variable
var18
-1
2
Atom observed(p8)
NegatedAtom observed(p8)
end_variable
begin_variable
var19
-1
2
Atom done(p8)
NegatedAtom done(p8)
end_variable
begin_variable
var20
-1
2
Atom observed(p74)
NegatedAtom observed(p74)
end_variable
begin_variable
var21
-1
2
Atom done(p74)
NegatedAtom done(p74)
end_variable
begin_variable
var22
-1
2
Atom observed(p72)
NegatedAtom observed(p72)
end_variable
begin_variable
var23
-1
2
Atom done(p72)
NegatedAtom done(p72)
end_variable
begin_variable
var24
-1
2
Atom observed(p71)
NegatedAtom observed(p71)
end_variable
begin_variable
var25
-1
2
Atom done(p71)
NegatedAtom done(p71)
end_variable
begin_variable
var26
-1
2
Atom observed(p7)
NegatedAtom observed(p7)
end_variable
begin_variable
var27
-1
2
Atom done(p7)
NegatedAtom done(p7)
end_variable
begin_variable
var28
-1
2
Atom observed(p69)
NegatedAtom observed(p69)
end_variable
begin_variable
var29
-1
2
Atom done(p69)
NegatedAtom done(p69)
end_variable
begin_variable
var30
-1
2
Atom observed(p68)
NegatedAtom observed(p68)
end_variable
begin_variable
var31
-1
2
Atom done(p68)
NegatedAtom done(p68)
end_variable
begin_variable
var32
-1
2
Atom observed(p67)
NegatedAtom observed(p67)
end_variable
begin_variable
var33
-1
2
Atom done(p67)
NegatedAtom done(p67)
end_variable
begin_variable
var34
-1
2
Atom observed(p66)
NegatedAtom observed(p66)
end_variable
begin_variable
var35
-1
2
Atom done(p66)
NegatedAtom done(p66)
end_variable
begin_variable
var36
-1
2
Atom observed(p64)
NegatedAtom observed(p64)
end_variable
begin_variable
var37
-1
2
Atom done(p64)
NegatedAtom done(p64)
end_variable
begin_variable
var38
-1
2
Atom observed(p61)
NegatedAtom observed(p61)
end_variable
begin_variable
var39
-1
2
Atom done(p61)
NegatedAtom done(p61)
end_variable
begin_variable
var40
-1
2
Atom observed(p5)
NegatedAtom observed(p5)
end_variable
begin_variable
var41
-1
2
Atom done(p5)
NegatedAtom done(p5)
end_variable
begin_variable
var42
-1
2
Atom observed(p48)
NegatedAtom observed(p48)
end_variable
begin_variable
var43
-1
2
Atom done(p48)
NegatedAtom done(p48)
end_variable
begin_variable
var44
-1
2
Atom observed(p45)
NegatedAtom observed(p45)
end_variable
begin_variable
var45
-1
2
Atom done(p45)
NegatedAtom done(p45)
end_variable
begin_variable
var46
-1
2
Atom observed(p424)
NegatedAtom observed(p424)
end_variable
begin_variable
var47
-1
2
Atom done(p424)
NegatedAtom done(p424)
end_variable
begin_variable
var48
-1
2
Atom observed(p423)
NegatedAtom observed(p423)
end_variable
begin_variable
var49
-1
2
Atom done(p423)
NegatedAtom done(p423)
end_variable
begin_variable
var50
-1
2
Atom observed(p420)
NegatedAtom observed(p420)
end_variable
begin_variable
var51
-1
2
Atom done(p420)
NegatedAtom done(p420)
end_variable
begin_variable
var52
-1
2
Atom observed(p418)
NegatedAtom observed(p418)
end_variable
begin_variable
var53
-1
2
Atom done(p418)
NegatedAtom done(p418)
end_variable
begin_variable
var54
-1
2
Atom observed(p416)
NegatedAtom observed(p416)
end_variable
begin_variable
var55
-1
2
Atom done(p416)
NegatedAtom done(p416)
end_variable
begin_variable
var56
-1
2
Atom observed(p415)
NegatedAtom observed(p415)
end_variable
begin_variable
var57
-1
2
Atom done(p415)
NegatedAtom done(p415)
end_variable
begin_variable
var58
-1
2
Atom observed(p414)
NegatedAtom observed(p414)
end_variable
begin_variable
var59
-1
2
Atom done(p414)
NegatedAtom done(p414)
end_variable
begin_variable
var60
-1
2
Atom observed(p412)
NegatedAtom observed(p412)
end_variable
begin_variable
var61
-1
2
Atom done(p412)
NegatedAtom done(p412)
end_variable
begin_variable
var62
-1
2
Atom observed(p410)
NegatedAtom observed(p410)
end_variable
begin_variable
var63
-1
2
Atom done(p410)
NegatedAtom done(p410)
end_variable
begin_variable
var64
-1
2
Atom observed(p408)
NegatedAtom observed(p408)
end_variable
begin_variable
var65
-1
2
Atom done(p408)
NegatedAtom done(p408)
end_variable
begin_variable
var66
-1
2
Atom observed(p407)
NegatedAtom observed(p407)
end_variable
begin_variable
var67
-1
2
Atom done(p407)
NegatedAtom done(p407)
end_variable
begin_variable
var68
-1
2
Atom observed(p405)
NegatedAtom observed(p405)
end_variable
begin_variable
var69
-1
2
Atom done(p405)
NegatedAtom done(p405)
end_variable
begin_variable
var70
-1
2
Atom observed(p403)
NegatedAtom observed(p403)
end_variable
begin_variable
var71
-1
2
Atom done(p403)
NegatedAtom done(p403)
end_variable
begin_variable
var72
-1
2
Atom observed(p401)
NegatedAtom observed(p401)
end_variable
begin_variable
var73
-1
2
Atom done(p401)
NegatedAtom done(p401)
end_variable
begin_variable
var74
-1
2
Atom observed(p400)
NegatedAtom observed(p400)
end_variable
begin_variable
var75
-1
2
Atom done(p400)
NegatedAtom done(p400)
end_variable
begin_variable
var76
-1
2
Atom observed(p399)
NegatedAtom observed(p399)
end_variable
begin_variable
var77
-1
2
Atom done(p399)
NegatedAtom done(p399)
end_variable
begin_variable
var78
-1
2
Atom observed(p397)
NegatedAtom observed(p397)
end_variable
begin_variable
var79
-1
2
Atom done(p397)
NegatedAtom done(p397)
end_variable
begin_variable
var80
-1
2
Atom observed(p396)
NegatedAtom observed(p396)
end_variable
begin_variable
var81
-1
2
Atom done(p396)
NegatedAtom done(p396)
end_variable
begin_variable
var82
-1
2
Atom observed(p394)
NegatedAtom observed(p394)
end_variable
begin_variable
var83
-1
2
Atom done(p394)
NegatedAtom done(p394)
end_variable
begin_variable
var84
-1
2
Atom observed(p392)
NegatedAtom observed(p392)
end_variable
begin_variable
var85
-1
2
Atom done(p392)
NegatedAtom done(p392)
end_variable
begin_variable
var86
-1
2
Atom observed(p389)
NegatedAtom observed(p389)
end_variable
begin_variable
var87
-1
2
Atom done(p389)
NegatedAtom done(p389)
end_variable
begin_variable
var88
-1
2
Atom observed(p388)
NegatedAtom observed(p388)
end_variable
begin_variable
var89
-1
2
Atom done(p388)
NegatedAtom done(p388)
end_variable
begin_variable
var90
-1
2
Atom observed(p386)
NegatedAtom observed(p386)
end_variable
begin_variable
var91
-1
2
Atom done(p386)
NegatedAtom done(p386)
end_variable
begin_variable
var92
-1
2
Atom observed(p381)
NegatedAtom observed(p381)
end_variable
begin_variable
var93
-1
2
Atom done(p381)
NegatedAtom done(p381)
end_variable
begin_variable
var94
-1
2
Atom observed(p380)
NegatedAtom observed(p380)
end_variable
begin_variable
var95
-1
2
Atom done(p380)
NegatedAtom done(p380)
end_variable
begin_variable
var96
-1
2
Atom observed(p377)
NegatedAtom observed(p377)
end_variable
begin_variable
var97
-1
2
Atom done(p377)
NegatedAtom done(p377)
end_variable
begin_variable
var98
-1
2
Atom observed(p375)
NegatedAtom observed(p375)
end_variable
begin_variable
var99
-1
2
Atom done(p375)
NegatedAtom done(p375)
end_variable
begin_variable
var100
-1
2
Atom observed(p373)
NegatedAtom observed(p373)
end_variable
begin_variable
var101
-1
2
Atom done(p373)
NegatedAtom done(p373)
end_variable
begin_variable
var102
-1
2
Atom observed(p370)
NegatedAtom observed(p370)
end_variable
begin_variable
var103
-1
2
Atom done(p370)
NegatedAtom done(p370)
end_variable
begin_variable
var104
-1
2
Atom observed(p37)
NegatedAtom observed(p37)
end_variable
begin_variable
var105
-1
2
Atom done(p37)
NegatedAtom done(p37)
end_variable
begin_variable
var106
-1
2
Atom observed(p368)
NegatedAtom observed(p368)
end_variable
begin_variable
var107
-1
2
Atom done(p368)
NegatedAtom done(p368)
end_variable
begin_variable
var108
-1
2
Atom observed(p365)
NegatedAtom observed(p365)
end_variable
begin_variable
var109
-1
2
Atom done(p365)
NegatedAtom done(p365)
end_variable
begin_variable
var110
-1
2
Atom observed(p360)
NegatedAtom observed(p360)
end_variable
begin_variable
var111
-1
2
Atom done(p360)
NegatedAtom done(p360)
end_variable
begin_variable
var112
-1
2
Atom observed(p358)
NegatedAtom observed(p358)
end_variable
begin_variable
var113
-1
2
Atom done(p358)
NegatedAtom done(p358)
end_variable
begin_variable
var114
-1
2
Atom observed(p357)
NegatedAtom observed(p357)
end_variable
begin_variable
var115
-1
2
Atom done(p357)
NegatedAtom done(p357)
end_variable
begin_variable
var116
-1
2
Atom observed(p354)
NegatedAtom observed(p354)
end_variable
begin_variable
var117
-1
2
Atom done(p354)
NegatedAtom done(p354)
end_variable
begin_variable
var118
-1
2
Atom observed(p353)
NegatedAtom observed(p353)
end_variable
begin_variable
var119
-1
2
Atom done(p353)
NegatedAtom done(p353)
end_variable
begin_variable
var120
-1
2
Atom observed(p351)
NegatedAtom observed(p351)
end_variable
begin_variable
var121
-1
2
Atom done(p351)
NegatedAtom done(p351)
end_variable
begin_variable
var122
-1
2
Atom observed(p349)
NegatedAtom observed(p349)
end_variable
begin_variable
var123
-1
2
Atom done(p349)
NegatedAtom done(p349)
end_variable
begin_variable
var124
-1
2
Atom observed(p347)
NegatedAtom observed(p347)
end_variable
begin_variable
var125
-1
2
Atom done(p347)
NegatedAtom done(p347)
end_variable
begin_variable
var126
-1
2
Atom observed(p346)
NegatedAtom observed(p346)
end_variable
begin_variable
var127
-1
2
Atom done(p346)
NegatedAtom done(p346)
end_variable
begin_variable
var128
-1
2
Atom observed(p344)
NegatedAtom observed(p344)
end_variable
begin_variable
var129
-1
2
Atom done(p344)
NegatedAtom done(p344)
end_variable
begin_variable
var130
-1
2
Atom observed(p342)
NegatedAtom observed(p342)
end_variable
begin_variable
var131
-1
2
Atom done(p342)
NegatedAtom done(p342)
end_variable
begin_variable
var132
-1
2
Atom observed(p341)
NegatedAtom observed(p341)
end_variable
begin_variable
var133
-1
2
Atom done(p341)
NegatedAtom done(p341)
end_variable
begin_variable
var134
-1
2
Atom observed(p34)
NegatedAtom observed(p34)
end_variable
begin_variable
var135
-1
2
Atom done(p34)
NegatedAtom done(p34)
end_variable
begin_variable
var136
-1
2
Atom observed(p339)
NegatedAtom observed(p339)
end_variable
begin_variable
var137
-1
2
Atom done(p339)
NegatedAtom done(p339)
end_variable
begin_variable
var138
-1
2
Atom observed(p338)
NegatedAtom observed(p338)
end_variable
begin_variable
var139
-1
2
Atom done(p338)
NegatedAtom done(p338)
end_variable
begin_variable
var140
-1
2
Atom observed(p336)
NegatedAtom observed(p336)
end_variable
begin_variable
var141
-1
2
Atom done(p336)
NegatedAtom done(p336)
end_variable
begin_variable
var142
-1
2
Atom observed(p333)
NegatedAtom observed(p333)
end_variable
begin_variable
var143
-1
2
Atom done(p333)
NegatedAtom done(p333)
end_variable
begin_variable
var144
-1
2
Atom observed(p325)
NegatedAtom observed(p325)
end_variable
begin_variable
var145
-1
2
Atom done(p325)
NegatedAtom done(p325)
end_variable
begin_variable
var146
-1
2
Atom observed(p323)
NegatedAtom observed(p323)
end_variable
begin_variable
var147
-1
2
Atom done(p323)
NegatedAtom done(p323)
end_variable
begin_variable
var148
-1
2
Atom observed(p320)
NegatedAtom observed(p320)
end_variable
begin_variable
var149
-1
2
Atom done(p320)
NegatedAtom done(p320)
end_variable
begin_variable
var150
-1
2
Atom observed(p319)
NegatedAtom observed(p319)
end_variable
begin_variable
var151
-1
2
Atom done(p319)
NegatedAtom done(p319)
end_variable
begin_variable
var152
-1
2
Atom observed(p314)
NegatedAtom observed(p314)
end_variable
begin_variable
var153
-1
2
Atom done(p314)
NegatedAtom done(p314)
end_variable
begin_variable
var154
-1
2
Atom observed(p31)
NegatedAtom observed(p31)
end_variable
begin_variable
var155
-1
2
Atom done(p31)
NegatedAtom done(p31)
end_variable
begin_variable
var156
-1
2
Atom observed(p309)
NegatedAtom observed(p309)
end_variable
begin_variable
var157
-1
2
Atom done(p309)
NegatedAtom done(p309)
end_variable
begin_variable
var158
-1
2
Atom observed(p303)
NegatedAtom observed(p303)
end_variable
begin_variable
var159
-1
2
Atom done(p303)
NegatedAtom done(p303)
end_variable
begin_variable
var160
-1
2
Atom observed(p301)
NegatedAtom observed(p301)
end_variable
begin_variable
var161
-1
2
Atom done(p301)
NegatedAtom done(p301)
end_variable
begin_variable
var162
-1
2
Atom observed(p299)
NegatedAtom observed(p299)
end_variable
begin_variable
var163
-1
2
Atom done(p299)
NegatedAtom done(p299)
end_variable
begin_variable
var164
-1
2
Atom observed(p297)
NegatedAtom observed(p297)
end_variable
begin_variable
var165
-1
2
Atom done(p297)
NegatedAtom done(p297)
end_variable
begin_variable
var166
-1
2
Atom observed(p293)
NegatedAtom observed(p293)
end_variable
begin_variable
var167
-1
2
Atom done(p293)
NegatedAtom done(p293)
end_variable
begin_variable
var168
-1
2
Atom observed(p289)
NegatedAtom observed(p289)
end_variable
begin_variable
var169
-1
2
Atom done(p289)
NegatedAtom done(p289)
end_variable
begin_variable
var170
-1
2
Atom observed(p288)
NegatedAtom observed(p288)
end_variable
begin_variable
var171
-1
2
Atom done(p288)
NegatedAtom done(p288)
end_variable
begin_variable
var172
-1
2
Atom observed(p284)
NegatedAtom observed(p284)
end_variable
begin_variable
var173
-1
2
Atom done(p284)
NegatedAtom done(p284)
end_variable
begin_variable
var174
-1
2
Atom observed(p283)
NegatedAtom observed(p283)
end_variable
begin_variable
var175
-1
2
Atom done(p283)
NegatedAtom done(p283)
end_variable
begin_variable
var176
-1
2
Atom observed(p279)
NegatedAtom observed(p279)
end_variable
begin_variable
var177
-1
2
Atom done(p279)
NegatedAtom done(p279)
end_variable
begin_variable
var178
-1
2
Atom observed(p273)
NegatedAtom observed(p273)
end_variable
begin_variable
var179
-1
2
Atom done(p273)
NegatedAtom done(p273)
end_variable
begin_variable
var180
-1
2
Atom observed(p267)
NegatedAtom observed(p267)
end_variable
begin_variable
var181
-1
2
Atom done(p267)
NegatedAtom done(p267)
end_variable
begin_variable
var182
-1
2
Atom observed(p262)
NegatedAtom observed(p262)
end_variable
begin_variable
var183
-1
2
Atom done(p262)
NegatedAtom done(p262)
end_variable
begin_variable
var184
-1
2
Atom observed(p256)
NegatedAtom observed(p256)
end_variable
begin_variable
var185
-1
2
Atom done(p256)
NegatedAtom done(p256)
end_variable
begin_variable
var186
-1
2
Atom observed(p255)
NegatedAtom observed(p255)
end_variable
begin_variable
var187
-1
2
Atom done(p255)
NegatedAtom done(p255)
end_variable
begin_variable
var188
-1
2
Atom observed(p253)
NegatedAtom observed(p253)
end_variable
begin_variable
var189
-1
2
Atom done(p253)
NegatedAtom done(p253)
end_variable
begin_variable
var190
-1
2
Atom observed(p249)
NegatedAtom observed(p249)
end_variable
begin_variable
var191
-1
2
Atom done(p249)
NegatedAtom done(p249)
end_variable
begin_variable
var192
-1
2
Atom observed(p248)
NegatedAtom observed(p248)
end_variable
begin_variable
var193
-1
2
Atom done(p248)
NegatedAtom done(p248)
end_variable
begin_variable
var194
-1
2
Atom observed(p246)
NegatedAtom observed(p246)
end_variable
begin_variable
var195
-1
2
Atom done(p246)
NegatedAtom done(p246)
end_variable
begin_variable
var196
-1
2
Atom observed(p244)
NegatedAtom observed(p244)
end_variable
begin_variable
var197
-1
2
Atom done(p244)
NegatedAtom done(p244)
end_variable
begin_variable
var198
-1
2
Atom observed(p243)
NegatedAtom observed(p243)
end_variable
begin_variable
var199
-1
2
Atom done(p243)
NegatedAtom done(p243)
end_variable
begin_variable
var200
-1
2
Atom observed(p240)
NegatedAtom observed(p240)
end_variable
begin_variable
var201
-1
2
Atom done(p240)
NegatedAtom done(p240)
end_variable
begin_variable
var202
-1
2
Atom observed(p24)
NegatedAtom observed(p24)
end_variable
begin_variable
var203
-1
2
Atom done(p24)
NegatedAtom done(p24)
end_variable
begin_variable
var204
-1
2
Atom observed(p238)
NegatedAtom observed(p238)
end_variable
begin_variable
var205
-1
2
Atom done(p238)
NegatedAtom done(p238)
end_variable
begin_variable
var206
-1
2
Atom observed(p236)
NegatedAtom observed(p236)
end_variable
begin_variable
var207
-1
2
Atom done(p236)
NegatedAtom done(p236)
end_variable
begin_variable
var208
-1
2
Atom observed(p234)
NegatedAtom observed(p234)
end_variable
begin_variable
var209
-1
2
Atom done(p234)
NegatedAtom done(p234)
end_variable
begin_variable
var210
-1
2
Atom observed(p233)
NegatedAtom observed(p233)
end_variable
begin_variable
var211
-1
2
Atom done(p233)
NegatedAtom done(p233)
end_variable
begin_variable
var212
-1
2
Atom observed(p231)
NegatedAtom observed(p231)
end_variable
begin_variable
var213
-1
2
Atom done(p231)
NegatedAtom done(p231)
end_variable
begin_variable
var214
-1
2
Atom observed(p226)
NegatedAtom observed(p226)
end_variable
begin_variable
var215
-1
2
Atom done(p226)
NegatedAtom done(p226)
end_variable
begin_variable
var216
-1
2
Atom observed(p223)
NegatedAtom observed(p223)
end_variable
begin_variable
var217
-1
2
Atom done(p223)
NegatedAtom done(p223)
end_variable
begin_variable
var218
-1
2
Atom observed(p222)
NegatedAtom observed(p222)
end_variable
begin_variable
var219
-1
2
Atom done(p222)
NegatedAtom done(p222)
end_variable
begin_variable
var220
-1
2
Atom observed(p220)
NegatedAtom observed(p220)
end_variable
begin_variable
var221
-1
2
Atom done(p220)
NegatedAtom done(p220)
end_variable
begin_variable
var222
-1
2
Atom observed(p22)
NegatedAtom observed(p22)
end_variable
begin_variable
var223
-1
2
Atom done(p22)
NegatedAtom done(p22)
end_variable
begin_variable
var224
-1
2
Atom observed(p218)
NegatedAtom observed(p218)
end_variable
begin_variable
var225
-1
2
Atom done(p218)
NegatedAtom done(p218)
end_variable
begin_variable
var226
-1
2
Atom observed(p216)
NegatedAtom observed(p216)
end_variable
begin_variable
var227
-1
2
Atom done(p216)
NegatedAtom done(p216)
end_variable
begin_variable
var228
-1
2
Atom observed(p214)
NegatedAtom observed(p214)
end_variable
begin_variable
var229
-1
2
Atom done(p214)
NegatedAtom done(p214)
end_variable
begin_variable
var230
-1
2
Atom observed(p213)
NegatedAtom observed(p213)
end_variable
begin_variable
var231
-1
2
Atom done(p213)
NegatedAtom done(p213)
end_variable
begin_variable
var232
-1
2
Atom observed(p211)
NegatedAtom observed(p211)
end_variable
begin_variable
var233
-1
2
Atom done(p211)
NegatedAtom done(p211)
end_variable
begin_variable
var234
-1
2
Atom observed(p21)
NegatedAtom observed(p21)
end_variable
begin_variable
var235
-1
2
Atom done(p21)
NegatedAtom done(p21)
end_variable
begin_variable
var236
-1
2
Atom observed(p205)
NegatedAtom observed(p205)
end_variable
begin_variable
var237
-1
2
Atom done(p205)
NegatedAtom done(p205)
end_variable
begin_variable
var238
-1
2
Atom observed(p199)
NegatedAtom observed(p199)
end_variable
begin_variable
var239
-1
2
Atom done(p199)
NegatedAtom done(p199)
end_variable
begin_variable
var240
-1
2
Atom observed(p196)
NegatedAtom observed(p196)
end_variable
begin_variable
var241
-1
2
Atom done(p196)
NegatedAtom done(p196)
end_variable
begin_variable
var242
-1
2
Atom observed(p194)
NegatedAtom observed(p194)
end_variable
begin_variable
var243
-1
2
Atom done(p194)
NegatedAtom done(p194)
end_variable
begin_variable
var244
-1
2
Atom observed(p191)
NegatedAtom observed(p191)
end_variable
begin_variable
var245
-1
2
Atom done(p191)
NegatedAtom done(p191)
end_variable
begin_variable
var246
-1
2
Atom observed(p19)
NegatedAtom observed(p19)
end_variable
begin_variable
var247
-1
2
Atom done(p19)
NegatedAtom done(p19)
end_variable
begin_variable
var248
-1
2
Atom observed(p189)
NegatedAtom observed(p189)
end_variable
begin_variable
var249
-1
2
Atom done(p189)
NegatedAtom done(p189)
end_variable
begin_variable
var250
-1
2
Atom observed(p187)
NegatedAtom observed(p187)
end_variable
begin_variable
var251
-1
2
Atom done(p187)
NegatedAtom done(p187)
end_variable
begin_variable
var252
-1
2
Atom observed(p182)
NegatedAtom observed(p182)
end_variable
begin_variable
var253
-1
2
Atom done(p182)
NegatedAtom done(p182)
end_variable
begin_variable
var254
-1
2
Atom observed(p173)
NegatedAtom observed(p173)
end_variable
begin_variable
var255
-1
2
Atom done(p173)
NegatedAtom done(p173)
end_variable
begin_variable
var256
-1
2
Atom observed(p17)
NegatedAtom observed(p17)
end_variable
begin_variable
var257
-1
2
Atom done(p17)
NegatedAtom done(p17)
end_variable
begin_variable
var258
-1
2
Atom observed(p169)
NegatedAtom observed(p169)
end_variable
begin_variable
var259
-1
2
Atom done(p169)
NegatedAtom done(p169)
end_variable
begin_variable
var260
-1
2
Atom observed(p16)
NegatedAtom observed(p16)
end_variable
begin_variable
var261
-1
2
Atom done(p16)
NegatedAtom done(p16)
end_variable
begin_variable
var262
-1
2
Atom observed(p158)
NegatedAtom observed(p158)
end_variable
begin_variable
var263
-1
2
Atom done(p158)
NegatedAtom done(p158)
end_variable
begin_variable
var264
-1
2
Atom observed(p155)
NegatedAtom observed(p155)
end_variable
begin_variable
var265
-1
2
Atom done(p155)
NegatedAtom done(p155)
end_variable
begin_variable
var266
-1
2
Atom observed(p150)
NegatedAtom observed(p150)
end_variable
begin_variable
var267
-1
2
Atom done(p150)
NegatedAtom done(p150)
end_variable
begin_variable
var268
-1
2
Atom observed(p15)
NegatedAtom observed(p15)
end_variable
begin_variable
var269
-1
2
Atom done(p15)
NegatedAtom done(p15)
end_variable
begin_variable
var270
-1
2
Atom observed(p149)
NegatedAtom observed(p149)
end_variable
begin_variable
var271
-1
2
Atom done(p149)
NegatedAtom done(p149)
end_variable
begin_variable
var272
-1
2
Atom observed(p147)
NegatedAtom observed(p147)
end_variable
begin_variable
var273
-1
2
Atom done(p147)
NegatedAtom done(p147)
end_variable
begin_variable
var274
-1
2
Atom observed(p143)
NegatedAtom observed(p143)
end_variable
begin_variable
var275
-1
2
Atom done(p143)
NegatedAtom done(p143)
end_variable
begin_variable
var276
-1
2
Atom observed(p136)
NegatedAtom observed(p136)
end_variable
begin_variable
var277
-1
2
Atom done(p136)
NegatedAtom done(p136)
end_variable
begin_variable
var278
-1
2
Atom observed(p135)
NegatedAtom observed(p135)
end_variable
begin_variable
var279
-1
2
Atom done(p135)
NegatedAtom done(p135)
end_variable
begin_variable
var280
-1
2
Atom observed(p13)
NegatedAtom observed(p13)
end_variable
begin_variable
var281
-1
2
Atom done(p13)
NegatedAtom done(p13)
end_variable
begin_variable
var282
-1
2
Atom observed(p123)
NegatedAtom observed(p123)
end_variable
begin_variable
var283
-1
2
Atom done(p123)
NegatedAtom done(p123)
end_variable
begin_variable
var284
-1
2
Atom observed(p121)
NegatedAtom observed(p121)
end_variable
begin_variable
var285
-1
2
Atom done(p121)
NegatedAtom done(p121)
end_variable
begin_variable
var286
-1
2
Atom observed(p117)
NegatedAtom observed(p117)
end_variable
begin_variable
var287
-1
2
Atom done(p117)
NegatedAtom done(p117)
end_variable
begin_variable
var288
-1
2
Atom observed(p115)
NegatedAtom observed(p115)
end_variable
begin_variable
var289
-1
2
Atom done(p115)
NegatedAtom done(p115)
end_variable
begin_variable
var290
-1
2
Atom observed(p113)
NegatedAtom observed(p113)
end_variable
begin_variable
var291
-1
2
Atom done(p113)
NegatedAtom done(p113)
end_variable
begin_variable
var292
-1
2
Atom observed(p11)
NegatedAtom observed(p11)
end_variable
begin_variable
var293
-1
2
Atom done(p11)
NegatedAtom done(p11)
end_variable
begin_variable
var294
-1
2
Atom observed(p108)
NegatedAtom observed(p108)
end_variable
begin_variable
var295
-1
2
Atom done(p108)
NegatedAtom done(p108)
end_variable
begin_variable
var296
-1
2
Atom observed(p106)
NegatedAtom observed(p106)
end_variable
begin_variable
var297
-1
2
Atom done(p106)
NegatedAtom done(p106)
end_variable
begin_variable
var298
-1
2
Atom observed(p105)
NegatedAtom observed(p105)
end_variable
begin_variable
var299
-1
2
Atom done(p105)
NegatedAtom done(p105)
end_variable
begin_variable
var300
-1
2
Atom observed(p10)
NegatedAtom observed(p10)
end_variable
begin_variable
var301
-1
2
Atom done(p10)
NegatedAtom done(p10)
end_variable
0
begin_state
1
19
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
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
151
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
157 0
159 0
161 0
163 0
165 0
167 0
169 0
171 0
173 0
175 0
177 0
179 0
181 0
183 0
185 0
187 0
189 0
191 0
193 0
195 0
197 0
199 0
201 0
203 0
205 0
207 0
209 0
211 0
213 0
215 0
217 0
219 0
221 0
223 0
225 0
227 0
229 0
231 0
233 0
235 0
237 0
239 0
241 0
243 0
245 0
247 0
249 0
251 0
253 0
255 0
257 0
259 0
261 0
263 0
265 0
267 0
269 0
271 0
273 0
275 0
277 0
279 0
281 0
283 0
285 0
287 0
289 0
291 0
293 0
295 0
297 0
299 0
301 0
end_goal
2101
begin_operator
collect p10
2
0 0
300 0
1
0 301 -1 0
0
end_operator
begin_operator
collect p105
2
0 0
298 0
1
0 299 -1 0
0
end_operator
begin_operator
collect p106
2
0 0
296 0
1
0 297 -1 0
0
end_operator
begin_operator
collect p108
2
0 0
294 0
1
0 295 -1 0
0
end_operator
begin_operator
collect p11
2
0 0
292 0
1
0 293 -1 0
0
end_operator
begin_operator
collect p113
2
0 0
290 0
1
0 291 -1 0
0
end_operator
begin_operator
collect p115
2
0 0
288 0
1
0 289 -1 0
0
end_operator
begin_operator
collect p117
2
0 0
286 0
1
0 287 -1 0
0
end_operator
begin_operator
collect p121
2
0 0
284 0
1
0 285 -1 0
0
end_operator
begin_operator
collect p123
2
0 0
282 0
1
0 283 -1 0
0
end_operator
begin_operator
collect p13
2
0 0
280 0
1
0 281 -1 0
0
end_operator
begin_operator
collect p135
2
0 0
278 0
1
0 279 -1 0
0
end_operator
begin_operator
collect p136
2
0 0
276 0
1
0 277 -1 0
0
end_operator
begin_operator
collect p143
2
0 0
274 0
1
0 275 -1 0
0
end_operator
begin_operator
collect p147
2
0 0
272 0
1
0 273 -1 0
0
end_operator
begin_operator
collect p149
2
0 0
270 0
1
0 271 -1 0
0
end_operator
begin_operator
collect p15
2
0 0
268 0
1
0 269 -1 0
0
end_operator
begin_operator
collect p150
2
0 0
266 0
1
0 267 -1 0
0
end_operator
begin_operator
collect p155
2
0 0
264 0
1
0 265 -1 0
0
end_operator
begin_operator
collect p158
2
0 0
262 0
1
0 263 -1 0
0
end_operator
begin_operator
collect p16
2
0 0
260 0
1
0 261 -1 0
0
end_operator
begin_operator
collect p169
2
0 0
258 0
1
0 259 -1 0
0
end_operator
begin_operator
collect p17
2
0 0
256 0
1
0 257 -1 0
0
end_operator
begin_operator
collect p173
2
0 0
254 0
1
0 255 -1 0
0
end_operator
begin_operator
collect p182
2
0 0
252 0
1
0 253 -1 0
0
end_operator
begin_operator
collect p187
2
0 0
250 0
1
0 251 -1 0
0
end_operator
begin_operator
collect p189
2
0 0
248 0
1
0 249 -1 0
0
end_operator
begin_operator
collect p19
2
0 0
246 0
1
0 247 -1 0
0
end_operator
begin_operator
collect p191
2
0 0
244 0
1
0 245 -1 0
0
end_operator
begin_operator
collect p194
2
0 0
242 0
1
0 243 -1 0
0
end_operator
begin_operator
collect p196
2
0 0
240 0
1
0 241 -1 0
0
end_operator
begin_operator
collect p199
2
0 0
238 0
1
0 239 -1 0
0
end_operator
begin_operator
collect p205
2
0 0
236 0
1
0 237 -1 0
0
end_operator
begin_operator
collect p21
2
0 0
234 0
1
0 235 -1 0
0
end_operator
begin_operator
collect p211
2
0 0
232 0
1
0 233 -1 0
0
end_operator
begin_operator
collect p213
2
0 0
230 0
1
0 231 -1 0
0
end_operator
begin_operator
collect p214
2
0 0
228 0
1
0 229 -1 0
0
end_operator
begin_operator
collect p216
2
0 0
226 0
1
0 227 -1 0
0
end_operator
begin_operator
collect p218
2
0 0
224 0
1
0 225 -1 0
0
end_operator
begin_operator
collect p22
2
0 0
222 0
1
0 223 -1 0
0
end_operator
begin_operator
collect p220
2
0 0
220 0
1
0 221 -1 0
0
end_operator
begin_operator
collect p222
2
0 0
218 0
1
0 219 -1 0
0
end_operator
begin_operator
collect p223
2
0 0
216 0
1
0 217 -1 0
0
end_operator
begin_operator
collect p226
2
0 0
214 0
1
0 215 -1 0
0
end_operator
begin_operator
collect p231
2
0 0
212 0
1
0 213 -1 0
0
end_operator
begin_operator
collect p233
2
0 0
210 0
1
0 211 -1 0
0
end_operator
begin_operator
collect p234
2
0 0
208 0
1
0 209 -1 0
0
end_operator
begin_operator
collect p236
2
0 0
206 0
1
0 207 -1 0
0
end_operator
begin_operator
collect p238
2
0 0
204 0
1
0 205 -1 0
0
end_operator
begin_operator
collect p24
2
0 0
202 0
1
0 203 -1 0
0
end_operator
begin_operator
collect p240
2
0 0
200 0
1
0 201 -1 0
0
end_operator
begin_operator
collect p243
2
0 0
198 0
1
0 199 -1 0
0
end_operator
begin_operator
collect p244
2
0 0
196 0
1
0 197 -1 0
0
end_operator
begin_operator
collect p246
2
0 0
194 0
1
0 195 -1 0
0
end_operator
begin_operator
collect p248
2
0 0
192 0
1
0 193 -1 0
0
end_operator
begin_operator
collect p249
2
0 0
190 0
1
0 191 -1 0
0
end_operator
begin_operator
collect p253
2
0 0
188 0
1
0 189 -1 0
0
end_operator
begin_operator
collect p255
2
0 0
186 0
1
0 187 -1 0
0
end_operator
begin_operator
collect p256
2
0 0
184 0
1
0 185 -1 0
0
end_operator
begin_operator
collect p262
2
0 0
182 0
1
0 183 -1 0
0
end_operator
begin_operator
collect p267
2
0 0
180 0
1
0 181 -1 0
0
end_operator
begin_operator
collect p273
2
0 0
178 0
1
0 179 -1 0
0
end_operator
begin_operator
collect p279
2
0 0
176 0
1
0 177 -1 0
0
end_operator
begin_operator
collect p283
2
0 0
174 0
1
0 175 -1 0
0
end_operator
begin_operator
collect p284
2
0 0
172 0
1
0 173 -1 0
0
end_operator
begin_operator
collect p288
2
0 0
170 0
1
0 171 -1 0
0
end_operator
begin_operator
collect p289
2
0 0
168 0
1
0 169 -1 0
0
end_operator
begin_operator
collect p293
2
0 0
166 0
1
0 167 -1 0
0
end_operator
begin_operator
collect p297
2
0 0
164 0
1
0 165 -1 0
0
end_operator
begin_operator
collect p299
2
0 0
162 0
1
0 163 -1 0
0
end_operator
begin_operator
collect p301
2
0 0
160 0
1
0 161 -1 0
0
end_operator
begin_operator
collect p303
2
0 0
158 0
1
0 159 -1 0
0
end_operator
begin_operator
collect p309
2
0 0
156 0
1
0 157 -1 0
0
end_operator
begin_operator
collect p31
2
0 0
154 0
1
0 155 -1 0
0
end_operator
begin_operator
collect p314
2
0 0
152 0
1
0 153 -1 0
0
end_operator
begin_operator
collect p319
2
0 0
150 0
1
0 151 -1 0
0
end_operator
begin_operator
collect p320
2
0 0
148 0
1
0 149 -1 0
0
end_operator
begin_operator
collect p323
2
0 0
146 0
1
0 147 -1 0
0
end_operator
begin_operator
collect p325
2
0 0
144 0
1
0 145 -1 0
0
end_operator
begin_operator
collect p333
2
0 0
142 0
1
0 143 -1 0
0
end_operator
begin_operator
collect p336
2
0 0
140 0
1
0 141 -1 0
0
end_operator
begin_operator
collect p338
2
0 0
138 0
1
0 139 -1 0
0
end_operator
begin_operator
collect p339
2
0 0
136 0
1
0 137 -1 0
0
end_operator
begin_operator
collect p34
2
0 0
134 0
1
0 135 -1 0
0
end_operator
begin_operator
collect p341
2
0 0
132 0
1
0 133 -1 0
0
end_operator
begin_operator
collect p342
2
0 0
130 0
1
0 131 -1 0
0
end_operator
begin_operator
collect p344
2
0 0
128 0
1
0 129 -1 0
0
end_operator
begin_operator
collect p346
2
0 0
126 0
1
0 127 -1 0
0
end_operator
begin_operator
collect p347
2
0 0
124 0
1
0 125 -1 0
0
end_operator
begin_operator
collect p349
2
0 0
122 0
1
0 123 -1 0
0
end_operator
begin_operator
collect p351
2
0 0
120 0
1
0 121 -1 0
0
end_operator
begin_operator
collect p353
2
0 0
118 0
1
0 119 -1 0
0
end_operator
begin_operator
collect p354
2
0 0
116 0
1
0 117 -1 0
0
end_operator
begin_operator
collect p357
2
0 0
114 0
1
0 115 -1 0
0
end_operator
begin_operator
collect p358
2
0 0
112 0
1
0 113 -1 0
0
end_operator
begin_operator
collect p360
2
0 0
110 0
1
0 111 -1 0
0
end_operator
begin_operator
collect p365
2
0 0
108 0
1
0 109 -1 0
0
end_operator
begin_operator
collect p368
2
0 0
106 0
1
0 107 -1 0
0
end_operator
begin_operator
collect p37
2
0 0
104 0
1
0 105 -1 0
0
end_operator
begin_operator
collect p370
2
0 0
102 0
1
0 103 -1 0
0
end_operator
begin_operator
collect p373
2
0 0
100 0
1
0 101 -1 0
0
end_operator
begin_operator
collect p375
2
0 0
98 0
1
0 99 -1 0
0
end_operator
begin_operator
collect p377
2
0 0
96 0
1
0 97 -1 0
0
end_operator
begin_operator
collect p380
2
0 0
94 0
1
0 95 -1 0
0
end_operator
begin_operator
collect p381
2
0 0
92 0
1
0 93 -1 0
0
end_operator
begin_operator
collect p386
2
0 0
90 0
1
0 91 -1 0
0
end_operator
begin_operator
collect p388
2
0 0
88 0
1
0 89 -1 0
0
end_operator
begin_operator
collect p389
2
0 0
86 0
1
0 87 -1 0
0
end_operator
begin_operator
collect p392
2
0 0
84 0
1
0 85 -1 0
0
end_operator
begin_operator
collect p394
2
0 0
82 0
1
0 83 -1 0
0
end_operator
begin_operator
collect p396
2
0 0
80 0
1
0 81 -1 0
0
end_operator
begin_operator
collect p397
2
0 0
78 0
1
0 79 -1 0
0
end_operator
begin_operator
collect p399
2
0 0
76 0
1
0 77 -1 0
0
end_operator
begin_operator
collect p400
2
0 0
74 0
1
0 75 -1 0
0
end_operator
begin_operator
collect p401
2
0 0
72 0
1
0 73 -1 0
0
end_operator
begin_operator
collect p403
2
0 0
70 0
1
0 71 -1 0
0
end_operator
begin_operator
collect p405
2
0 0
68 0
1
0 69 -1 0
0
end_operator
begin_operator
collect p407
2
0 0
66 0
1
0 67 -1 0
0
end_operator
begin_operator
collect p408
2
0 0
64 0
1
0 65 -1 0
0
end_operator
begin_operator
collect p410
2
0 0
62 0
1
0 63 -1 0
0
end_operator
begin_operator
collect p412
2
0 0
60 0
1
0 61 -1 0
0
end_operator
begin_operator
collect p414
2
0 0
58 0
1
0 59 -1 0
0
end_operator
begin_operator
collect p415
2
0 0
56 0
1
0 57 -1 0
0
end_operator
begin_operator
collect p416
2
0 0
54 0
1
0 55 -1 0
0
end_operator
begin_operator
collect p418
2
0 0
52 0
1
0 53 -1 0
0
end_operator
begin_operator
collect p420
2
0 0
50 0
1
0 51 -1 0
0
end_operator
begin_operator
collect p423
2
0 0
48 0
1
0 49 -1 0
0
end_operator
begin_operator
collect p424
2
0 0
46 0
1
0 47 -1 0
0
end_operator
begin_operator
collect p45
2
0 0
44 0
1
0 45 -1 0
0
end_operator
begin_operator
collect p48
2
0 0
42 0
1
0 43 -1 0
0
end_operator
begin_operator
collect p5
2
0 0
40 0
1
0 41 -1 0
0
end_operator
begin_operator
collect p61
2
0 0
38 0
1
0 39 -1 0
0
end_operator
begin_operator
collect p64
2
0 0
36 0
1
0 37 -1 0
0
end_operator
begin_operator
collect p66
2
0 0
34 0
1
0 35 -1 0
0
end_operator
begin_operator
collect p67
2
0 0
32 0
1
0 33 -1 0
0
end_operator
begin_operator
collect p68
2
0 0
30 0
1
0 31 -1 0
0
end_operator
begin_operator
collect p69
2
0 0
28 0
1
0 29 -1 0
0
end_operator
begin_operator
collect p7
2
0 0
26 0
1
0 27 -1 0
0
end_operator
begin_operator
collect p71
2
0 0
24 0
1
0 25 -1 0
0
end_operator
begin_operator
collect p72
2
0 0
22 0
1
0 23 -1 0
0
end_operator
begin_operator
collect p74
2
0 0
20 0
1
0 21 -1 0
0
end_operator
begin_operator
collect p8
2
0 0
18 0
1
0 19 -1 0
0
end_operator
begin_operator
collect p81
2
0 0
16 0
1
0 17 -1 0
0
end_operator
begin_operator
collect p84
2
0 0
14 0
1
0 15 -1 0
0
end_operator
begin_operator
collect p85
2
0 0
12 0
1
0 13 -1 0
0
end_operator
begin_operator
collect p88
2
0 0
10 0
1
0 11 -1 0
0
end_operator
begin_operator
collect p90
2
0 0
8 0
1
0 9 -1 0
0
end_operator
begin_operator
collect p95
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
forgo p10
1
0 0
1
0 301 -1 0
1040
end_operator
begin_operator
forgo p105
1
0 0
1
0 299 -1 0
714
end_operator
begin_operator
forgo p106
1
0 0
1
0 297 -1 0
1311
end_operator
begin_operator
forgo p108
1
0 0
1
0 295 -1 0
984
end_operator
begin_operator
forgo p11
1
0 0
1
0 293 -1 0
534
end_operator
begin_operator
forgo p113
1
0 0
1
0 291 -1 0
1155
end_operator
begin_operator
forgo p115
1
0 0
1
0 289 -1 0
759
end_operator
begin_operator
forgo p117
1
0 0
1
0 287 -1 0
979
end_operator
begin_operator
forgo p121
1
0 0
1
0 285 -1 0
700
end_operator
begin_operator
forgo p123
1
0 0
1
0 283 -1 0
1590
end_operator
begin_operator
forgo p13
1
0 0
1
0 281 -1 0
861
end_operator
begin_operator
forgo p135
1
0 0
1
0 279 -1 0
849
end_operator
begin_operator
forgo p136
1
0 0
1
0 277 -1 0
519
end_operator
begin_operator
forgo p143
1
0 0
1
0 275 -1 0
591
end_operator
begin_operator
forgo p147
1
0 0
1
0 273 -1 0
515
end_operator
begin_operator
forgo p149
1
0 0
1
0 271 -1 0
783
end_operator
begin_operator
forgo p15
1
0 0
1
0 269 -1 0
594
end_operator
begin_operator
forgo p150
1
0 0
1
0 267 -1 0
476
end_operator
begin_operator
forgo p155
1
0 0
1
0 265 -1 0
515
end_operator
begin_operator
forgo p158
1
0 0
1
0 263 -1 0
614
end_operator
begin_operator
forgo p16
1
0 0
1
0 261 -1 0
1115
end_operator
begin_operator
forgo p169
1
0 0
1
0 259 -1 0
421
end_operator
begin_operator
forgo p17
1
0 0
1
0 257 -1 0
505
end_operator
begin_operator
forgo p173
1
0 0
1
0 255 -1 0
1283
end_operator
begin_operator
forgo p182
1
0 0
1
0 253 -1 0
905
end_operator
begin_operator
forgo p187
1
0 0
1
0 251 -1 0
1025
end_operator
begin_operator
forgo p189
1
0 0
1
0 249 -1 0
1595
end_operator
begin_operator
forgo p19
1
0 0
1
0 247 -1 0
755
end_operator
begin_operator
forgo p191
1
0 0
1
0 245 -1 0
666
end_operator
begin_operator
forgo p194
1
0 0
1
0 243 -1 0
1329
end_operator
begin_operator
forgo p196
1
0 0
1
0 241 -1 0
849
end_operator
begin_operator
forgo p199
1
0 0
1
0 239 -1 0
1015
end_operator
begin_operator
forgo p205
1
0 0
1
0 237 -1 0
789
end_operator
begin_operator
forgo p21
1
0 0
1
0 235 -1 0
533
end_operator
begin_operator
forgo p211
1
0 0
1
0 233 -1 0
1393
end_operator
begin_operator
forgo p213
1
0 0
1
0 231 -1 0
471
end_operator
begin_operator
forgo p214
1
0 0
1
0 229 -1 0
818
end_operator
begin_operator
forgo p216
1
0 0
1
0 227 -1 0
1218
end_operator
begin_operator
forgo p218
1
0 0
1
0 225 -1 0
496
end_operator
begin_operator
forgo p22
1
0 0
1
0 223 -1 0
1023
end_operator
begin_operator
forgo p220
1
0 0
1
0 221 -1 0
1678
end_operator
begin_operator
forgo p222
1
0 0
1
0 219 -1 0
2060
end_operator
begin_operator
forgo p223
1
0 0
1
0 217 -1 0
407
end_operator
begin_operator
forgo p226
1
0 0
1
0 215 -1 0
450
end_operator
begin_operator
forgo p231
1
0 0
1
0 213 -1 0
1206
end_operator
begin_operator
forgo p233
1
0 0
1
0 211 -1 0
436
end_operator
begin_operator
forgo p234
1
0 0
1
0 209 -1 0
1117
end_operator
begin_operator
forgo p236
1
0 0
1
0 207 -1 0
640
end_operator
begin_operator
forgo p238
1
0 0
1
0 205 -1 0
1939
end_operator
begin_operator
forgo p24
1
0 0
1
0 203 -1 0
711
end_operator
begin_operator
forgo p240
1
0 0
1
0 201 -1 0
391
end_operator
begin_operator
forgo p243
1
0 0
1
0 199 -1 0
1863
end_operator
begin_operator
forgo p244
1
0 0
1
0 197 -1 0
752
end_operator
begin_operator
forgo p246
1
0 0
1
0 195 -1 0
582
end_operator
begin_operator
forgo p248
1
0 0
1
0 193 -1 0
1479
end_operator
begin_operator
forgo p249
1
0 0
1
0 191 -1 0
696
end_operator
begin_operator
forgo p253
1
0 0
1
0 189 -1 0
602
end_operator
begin_operator
forgo p255
1
0 0
1
0 187 -1 0
1510
end_operator
begin_operator
forgo p256
1
0 0
1
0 185 -1 0
546
end_operator
begin_operator
forgo p262
1
0 0
1
0 183 -1 0
932
end_operator
begin_operator
forgo p267
1
0 0
1
0 181 -1 0
902
end_operator
begin_operator
forgo p273
1
0 0
1
0 179 -1 0
507
end_operator
begin_operator
forgo p279
1
0 0
1
0 177 -1 0
967
end_operator
begin_operator
forgo p283
1
0 0
1
0 175 -1 0
842
end_operator
begin_operator
forgo p284
1
0 0
1
0 173 -1 0
513
end_operator
begin_operator
forgo p288
1
0 0
1
0 171 -1 0
1535
end_operator
begin_operator
forgo p289
1
0 0
1
0 169 -1 0
613
end_operator
begin_operator
forgo p293
1
0 0
1
0 167 -1 0
1371
end_operator
begin_operator
forgo p297
1
0 0
1
0 165 -1 0
927
end_operator
begin_operator
forgo p299
1
0 0
1
0 163 -1 0
1070
end_operator
begin_operator
forgo p301
1
0 0
1
0 161 -1 0
694
end_operator
begin_operator
forgo p303
1
0 0
1
0 159 -1 0
410
end_operator
begin_operator
forgo p309
1
0 0
1
0 157 -1 0
1297
end_operator
begin_operator
forgo p31
1
0 0
1
0 155 -1 0
893
end_operator
begin_operator
forgo p314
1
0 0
1
0 153 -1 0
425
end_operator
begin_operator
forgo p319
1
0 0
1
0 151 -1 0
382
end_operator
begin_operator
forgo p320
1
0 0
1
0 149 -1 0
1163
end_operator
begin_operator
forgo p323
1
0 0
1
0 147 -1 0
1753
end_operator
begin_operator
forgo p325
1
0 0
1
0 145 -1 0
919
end_operator
begin_operator
forgo p333
1
0 0
1
0 143 -1 0
1814
end_operator
begin_operator
forgo p336
1
0 0
1
0 141 -1 0
401
end_operator
begin_operator
forgo p338
1
0 0
1
0 139 -1 0
766
end_operator
begin_operator
forgo p339
1
0 0
1
0 137 -1 0
1239
end_operator
begin_operator
forgo p34
1
0 0
1
0 135 -1 0
704
end_operator
begin_operator
forgo p341
1
0 0
1
0 133 -1 0
1011
end_operator
begin_operator
forgo p342
1
0 0
1
0 131 -1 0
490
end_operator
begin_operator
forgo p344
1
0 0
1
0 129 -1 0
679
end_operator
begin_operator
forgo p346
1
0 0
1
0 127 -1 0
2240
end_operator
begin_operator
forgo p347
1
0 0
1
0 125 -1 0
467
end_operator
begin_operator
forgo p349
1
0 0
1
0 123 -1 0
665
end_operator
begin_operator
forgo p351
1
0 0
1
0 121 -1 0
1267
end_operator
begin_operator
forgo p353
1
0 0
1
0 119 -1 0
1436
end_operator
begin_operator
forgo p354
1
0 0
1
0 117 -1 0
737
end_operator
begin_operator
forgo p357
1
0 0
1
0 115 -1 0
1553
end_operator
begin_operator
forgo p358
1
0 0
1
0 113 -1 0
588
end_operator
begin_operator
forgo p360
1
0 0
1
0 111 -1 0
875
end_operator
begin_operator
forgo p365
1
0 0
1
0 109 -1 0
2006
end_operator
begin_operator
forgo p368
1
0 0
1
0 107 -1 0
1625
end_operator
begin_operator
forgo p37
1
0 0
1
0 105 -1 0
1240
end_operator
begin_operator
forgo p370
1
0 0
1
0 103 -1 0
1922
end_operator
begin_operator
forgo p373
1
0 0
1
0 101 -1 0
1336
end_operator
begin_operator
forgo p375
1
0 0
1
0 99 -1 0
764
end_operator
begin_operator
forgo p377
1
0 0
1
0 97 -1 0
1741
end_operator
begin_operator
forgo p380
1
0 0
1
0 95 -1 0
437
end_operator
begin_operator
forgo p381
1
0 0
1
0 93 -1 0
1230
end_operator
begin_operator
forgo p386
1
0 0
1
0 91 -1 0
1439
end_operator
begin_operator
forgo p388
1
0 0
1
0 89 -1 0
525
end_operator
begin_operator
forgo p389
1
0 0
1
0 87 -1 0
1688
end_operator
begin_operator
forgo p392
1
0 0
1
0 85 -1 0
1328
end_operator
begin_operator
forgo p394
1
0 0
1
0 83 -1 0
807
end_operator
begin_operator
forgo p396
1
0 0
1
0 81 -1 0
550
end_operator
begin_operator
forgo p397
1
0 0
1
0 79 -1 0
1573
end_operator
begin_operator
forgo p399
1
0 0
1
0 77 -1 0
787
end_operator
begin_operator
forgo p400
1
0 0
1
0 75 -1 0
448
end_operator
begin_operator
forgo p401
1
0 0
1
0 73 -1 0
1043
end_operator
begin_operator
forgo p403
1
0 0
1
0 71 -1 0
638
end_operator
begin_operator
forgo p405
1
0 0
1
0 69 -1 0
908
end_operator
begin_operator
forgo p407
1
0 0
1
0 67 -1 0
518
end_operator
begin_operator
forgo p408
1
0 0
1
0 65 -1 0
1004
end_operator
begin_operator
forgo p410
1
0 0
1
0 63 -1 0
717
end_operator
begin_operator
forgo p412
1
0 0
1
0 61 -1 0
1076
end_operator
begin_operator
forgo p414
1
0 0
1
0 59 -1 0
664
end_operator
begin_operator
forgo p415
1
0 0
1
0 57 -1 0
388
end_operator
begin_operator
forgo p416
1
0 0
1
0 55 -1 0
911
end_operator
begin_operator
forgo p418
1
0 0
1
0 53 -1 0
602
end_operator
begin_operator
forgo p420
1
0 0
1
0 51 -1 0
1091
end_operator
begin_operator
forgo p423
1
0 0
1
0 49 -1 0
965
end_operator
begin_operator
forgo p424
1
0 0
1
0 47 -1 0
431
end_operator
begin_operator
forgo p45
1
0 0
1
0 45 -1 0
1500
end_operator
begin_operator
forgo p48
1
0 0
1
0 43 -1 0
1387
end_operator
begin_operator
forgo p5
1
0 0
1
0 41 -1 0
584
end_operator
begin_operator
forgo p61
1
0 0
1
0 39 -1 0
1647
end_operator
begin_operator
forgo p64
1
0 0
1
0 37 -1 0
687
end_operator
begin_operator
forgo p66
1
0 0
1
0 35 -1 0
1892
end_operator
begin_operator
forgo p67
1
0 0
1
0 33 -1 0
1293
end_operator
begin_operator
forgo p68
1
0 0
1
0 31 -1 0
384
end_operator
begin_operator
forgo p69
1
0 0
1
0 29 -1 0
865
end_operator
begin_operator
forgo p7
1
0 0
1
0 27 -1 0
1139
end_operator
begin_operator
forgo p71
1
0 0
1
0 25 -1 0
2116
end_operator
begin_operator
forgo p72
1
0 0
1
0 23 -1 0
413
end_operator
begin_operator
forgo p74
1
0 0
1
0 21 -1 0
945
end_operator
begin_operator
forgo p8
1
0 0
1
0 19 -1 0
436
end_operator
begin_operator
forgo p81
1
0 0
1
0 17 -1 0
413
end_operator
begin_operator
forgo p84
1
0 0
1
0 15 -1 0
570
end_operator
begin_operator
forgo p85
1
0 0
1
0 13 -1 0
1418
end_operator
begin_operator
forgo p88
1
0 0
1
0 11 -1 0
425
end_operator
begin_operator
forgo p90
1
0 0
1
0 9 -1 0
1550
end_operator
begin_operator
forgo p95
1
0 0
1
0 7 -1 0
1179
end_operator
begin_operator
forgo p97
1
0 0
1
0 5 -1 0
1844
end_operator
begin_operator
forgo p99
1
0 0
1
0 3 -1 0
554
end_operator
begin_operator
goto p0 p10
1
0 1
1
0 1 0 1
2093
end_operator
begin_operator
goto p0 p105
1
0 1
1
0 1 0 2
1356
end_operator
begin_operator
goto p0 p106
1
0 1
1
0 1 0 3
1528
end_operator
begin_operator
goto p0 p108
1
0 1
1
0 1 0 4
1872
end_operator
begin_operator
goto p0 p11
1
0 1
1
0 1 0 5
2303
end_operator
begin_operator
goto p0 p113
1
0 1
1
0 1 0 6
2857
end_operator
begin_operator
goto p0 p115
1
0 1
1
0 1 0 7
3276
end_operator
begin_operator
goto p0 p117
1
0 1
1
0 1 0 8
3695
end_operator
begin_operator
goto p0 p121
1
0 1
1
0 1 0 9
4532
end_operator
begin_operator
goto p0 p123
1
0 1
1
0 1 0 10
4951
end_operator
begin_operator
goto p0 p13
1
0 1
1
0 1 0 11
2721
end_operator
begin_operator
goto p0 p135
1
0 1
1
0 1 0 12
2340
end_operator
begin_operator
goto p0 p136
1
0 1
1
0 1 0 13
2534
end_operator
begin_operator
goto p0 p143
1
0 1
1
0 1 0 14
3938
end_operator
begin_operator
goto p0 p147
1
0 1
1
0 1 0 15
4775
end_operator
begin_operator
goto p0 p149
1
0 1
1
0 1 0 16
5194
end_operator
begin_operator
goto p0 p15
1
0 1
1
0 1 0 17
3140
end_operator
begin_operator
goto p0 p150
1
0 1
1
0 1 0 18
1256
end_operator
begin_operator
goto p0 p153
1
0 1
1
0 1 0 19
1404
end_operator
begin_operator
goto p0 p155
1
0 1
1
0 1 0 20
1652
end_operator
begin_operator
goto p0 p158
1
0 1
1
0 1 0 21
2120
end_operator
begin_operator
goto p0 p16
1
0 1
1
0 1 0 22
3349
end_operator
begin_operator
goto p0 p169
1
0 1
1
0 1 0 23
4181
end_operator
begin_operator
goto p0 p17
1
0 1
1
0 1 0 24
3559
end_operator
begin_operator
goto p0 p173
1
0 1
1
0 1 0 25
5019
end_operator
begin_operator
goto p0 p182
1
0 1
1
0 1 0 26
2072
end_operator
begin_operator
goto p0 p187
1
0 1
1
0 1 0 27
2933
end_operator
begin_operator
goto p0 p189
1
0 1
1
0 1 0 28
3277
end_operator
begin_operator
goto p0 p19
1
0 1
1
0 1 0 29
3977
end_operator
begin_operator
goto p0 p191
1
0 1
1
0 1 0 30
3664
end_operator
begin_operator
goto p0 p194
1
0 1
1
0 1 0 31
4246
end_operator
begin_operator
goto p0 p196
1
0 1
1
0 1 0 32
4634
end_operator
begin_operator
goto p0 p199
1
0 1
1
0 1 0 33
5262
end_operator
begin_operator
goto p0 p205
1
0 1
1
0 1 0 34
1996
end_operator
begin_operator
goto p0 p21
1
0 1
1
0 1 0 35
4396
end_operator
begin_operator
goto p0 p211
1
0 1
1
0 1 0 36
2885
end_operator
begin_operator
goto p0 p213
1
0 1
1
0 1 0 37
3229
end_operator
begin_operator
goto p0 p214
1
0 1
1
0 1 0 38
3401
end_operator
begin_operator
goto p0 p216
1
0 1
1
0 1 0 39
3745
end_operator
begin_operator
goto p0 p218
1
0 1
1
0 1 0 40
4133
end_operator
begin_operator
goto p0 p22
1
0 1
1
0 1 0 41
4605
end_operator
begin_operator
goto p0 p220
1
0 1
1
0 1 0 42
4520
end_operator
begin_operator
goto p0 p222
1
0 1
1
0 1 0 43
4908
end_operator
begin_operator
goto p0 p223
1
0 1
1
0 1 0 44
5102
end_operator
begin_operator
goto p0 p226
1
0 1
1
0 1 0 45
1918
end_operator
begin_operator
goto p0 p231
1
0 1
1
0 1 0 46
2292
end_operator
begin_operator
goto p0 p233
1
0 1
1
0 1 0 47
2540
end_operator
begin_operator
goto p0 p234
1
0 1
1
0 1 0 48
2664
end_operator
begin_operator
goto p0 p236
1
0 1
1
0 1 0 49
3009
end_operator
begin_operator
goto p0 p238
1
0 1
1
0 1 0 50
3353
end_operator
begin_operator
goto p0 p24
1
0 1
1
0 1 0 51
5024
end_operator
begin_operator
goto p0 p240
1
0 1
1
0 1 0 52
3697
end_operator
begin_operator
goto p0 p243
1
0 1
1
0 1 0 53
4213
end_operator
begin_operator
goto p0 p244
1
0 1
1
0 1 0 54
4407
end_operator
begin_operator
goto p0 p246
1
0 1
1
0 1 0 55
4795
end_operator
begin_operator
goto p0 p248
1
0 1
1
0 1 0 56
5182
end_operator
begin_operator
goto p0 p249
1
0 1
1
0 1 0 57
5376
end_operator
begin_operator
goto p0 p253
1
0 1
1
0 1 0 58
2195
end_operator
begin_operator
goto p0 p255
1
0 1
1
0 1 0 59
2340
end_operator
begin_operator
goto p0 p256
1
0 1
1
0 1 0 60
2464
end_operator
begin_operator
goto p0 p262
1
0 1
1
0 1 0 61
3305
end_operator
begin_operator
goto p0 p267
1
0 1
1
0 1 0 62
4165
end_operator
begin_operator
goto p0 p273
1
0 1
1
0 1 0 63
5263
end_operator
begin_operator
goto p0 p279
1
0 1
1
0 1 0 64
2454
end_operator
begin_operator
goto p0 p283
1
0 1
1
0 1 0 65
2885
end_operator
begin_operator
goto p0 p284
1
0 1
1
0 1 0 66
3009
end_operator
begin_operator
goto p0 p288
1
0 1
1
0 1 0 67
3601
end_operator
begin_operator
goto p0 p289
1
0 1
1
0 1 0 68
3773
end_operator
begin_operator
goto p0 p293
1
0 1
1
0 1 0 69
4461
end_operator
begin_operator
goto p0 p297
1
0 1
1
0 1 0 70
5149
end_operator
begin_operator
goto p0 p299
1
0 1
1
0 1 0 71
5537
end_operator
begin_operator
goto p0 p301
1
0 1
1
0 1 0 72
2546
end_operator
begin_operator
goto p0 p303
1
0 1
1
0 1 0 73
2614
end_operator
begin_operator
goto p0 p309
1
0 1
1
0 1 0 74
3181
end_operator
begin_operator
goto p0 p31
1
0 1
1
0 1 0 75
1290
end_operator
begin_operator
goto p0 p314
1
0 1
1
0 1 0 76
3897
end_operator
begin_operator
goto p0 p319
1
0 1
1
0 1 0 77
4757
end_operator
begin_operator
goto p0 p320
1
0 1
1
0 1 0 78
4929
end_operator
begin_operator
goto p0 p323
1
0 1
1
0 1 0 79
5445
end_operator
begin_operator
goto p0 p325
1
0 1
1
0 1 0 80
2721
end_operator
begin_operator
goto p0 p333
1
0 1
1
0 1 0 81
3229
end_operator
begin_operator
goto p0 p336
1
0 1
1
0 1 0 82
3601
end_operator
begin_operator
goto p0 p338
1
0 1
1
0 1 0 83
3849
end_operator
begin_operator
goto p0 p339
1
0 1
1
0 1 0 84
4021
end_operator
begin_operator
goto p0 p34
1
0 1
1
0 1 0 85
1918
end_operator
begin_operator
goto p0 p341
1
0 1
1
0 1 0 86
4365
end_operator
begin_operator
goto p0 p342
1
0 1
1
0 1 0 87
4537
end_operator
begin_operator
goto p0 p344
1
0 1
1
0 1 0 88
4881
end_operator
begin_operator
goto p0 p346
1
0 1
1
0 1 0 89
5225
end_operator
begin_operator
goto p0 p347
1
0 1
1
0 1 0 90
5397
end_operator
begin_operator
goto p0 p349
1
0 1
1
0 1 0 91
5741
end_operator
begin_operator
goto p0 p351
1
0 1
1
0 1 0 92
2965
end_operator
begin_operator
goto p0 p353
1
0 1
1
0 1 0 93
3033
end_operator
begin_operator
goto p0 p354
1
0 1
1
0 1 0 94
3067
end_operator
begin_operator
goto p0 p357
1
0 1
1
0 1 0 95
3277
end_operator
begin_operator
goto p0 p358
1
0 1
1
0 1 0 96
3401
end_operator
begin_operator
goto p0 p360
1
0 1
1
0 1 0 97
3649
end_operator
begin_operator
goto p0 p365
1
0 1
1
0 1 0 98
4317
end_operator
begin_operator
goto p0 p368
1
0 1
1
0 1 0 99
4833
end_operator
begin_operator
goto p0 p37
1
0 1
1
0 1 0 100
2546
end_operator
begin_operator
goto p0 p370
1
0 1
1
0 1 0 101
5177
end_operator
begin_operator
goto p0 p373
1
0 1
1
0 1 0 102
5693
end_operator
begin_operator
goto p0 p375
1
0 1
1
0 1 0 103
3140
end_operator
begin_operator
goto p0 p377
1
0 1
1
0 1 0 104
3208
end_operator
begin_operator
goto p0 p380
1
0 1
1
0 1 0 105
3310
end_operator
begin_operator
goto p0 p381
1
0 1
1
0 1 0 106
3390
end_operator
begin_operator
goto p0 p386
1
0 1
1
0 1 0 107
3945
end_operator
begin_operator
goto p0 p388
1
0 1
1
0 1 0 108
4193
end_operator
begin_operator
goto p0 p389
1
0 1
1
0 1 0 109
4317
end_operator
begin_operator
goto p0 p392
1
0 1
1
0 1 0 110
4785
end_operator
begin_operator
goto p0 p394
1
0 1
1
0 1 0 111
5129
end_operator
begin_operator
goto p0 p396
1
0 1
1
0 1 0 112
5473
end_operator
begin_operator
goto p0 p397
1
0 1
1
0 1 0 113
5645
end_operator
begin_operator
goto p0 p399
1
0 1
1
0 1 0 114
5989
end_operator
begin_operator
goto p0 p400
1
0 1
1
0 1 0 115
3349
end_operator
begin_operator
goto p0 p401
1
0 1
1
0 1 0 116
3383
end_operator
begin_operator
goto p0 p403
1
0 1
1
0 1 0 117
3451
end_operator
begin_operator
goto p0 p405
1
0 1
1
0 1 0 118
3519
end_operator
begin_operator
goto p0 p407
1
0 1
1
0 1 0 119
3664
end_operator
begin_operator
goto p0 p408
1
0 1
1
0 1 0 120
3745
end_operator
begin_operator
goto p0 p410
1
0 1
1
0 1 0 121
3993
end_operator
begin_operator
goto p0 p412
1
0 1
1
0 1 0 122
4241
end_operator
begin_operator
goto p0 p414
1
0 1
1
0 1 0 123
4489
end_operator
begin_operator
goto p0 p415
1
0 1
1
0 1 0 124
4613
end_operator
begin_operator
goto p0 p416
1
0 1
1
0 1 0 125
4737
end_operator
begin_operator
goto p0 p418
1
0 1
1
0 1 0 126
5081
end_operator
begin_operator
goto p0 p420
1
0 1
1
0 1 0 127
5425
end_operator
begin_operator
goto p0 p423
1
0 1
1
0 1 0 128
5941
end_operator
begin_operator
goto p0 p424
1
0 1
1
0 1 0 129
6113
end_operator
begin_operator
goto p0 p45
1
0 1
1
0 1 0 130
4221
end_operator
begin_operator
goto p0 p48
1
0 1
1
0 1 0 131
4849
end_operator
begin_operator
goto p0 p5
1
0 1
1
0 1 0 132
1047
end_operator
begin_operator
goto p0 p61
1
0 1
1
0 1 0 133
2371
end_operator
begin_operator
goto p0 p64
1
0 1
1
0 1 0 134
2999
end_operator
begin_operator
goto p0 p66
1
0 1
1
0 1 0 135
3417
end_operator
begin_operator
goto p0 p67
1
0 1
1
0 1 0 136
3627
end_operator
begin_operator
goto p0 p68
1
0 1
1
0 1 0 137
3836
end_operator
begin_operator
goto p0 p69
1
0 1
1
0 1 0 138
4045
end_operator
begin_operator
goto p0 p7
1
0 1
1
0 1 0 139
1465
end_operator
begin_operator
goto p0 p71
1
0 1
1
0 1 0 140
4464
end_operator
begin_operator
goto p0 p72
1
0 1
1
0 1 0 141
4673
end_operator
begin_operator
goto p0 p74
1
0 1
1
0 1 0 142
5092
end_operator
begin_operator
goto p0 p8
1
0 1
1
0 1 0 143
1675
end_operator
begin_operator
goto p0 p81
1
0 1
1
0 1 0 144
1404
end_operator
begin_operator
goto p0 p84
1
0 1
1
0 1 0 145
1986
end_operator
begin_operator
goto p0 p85
1
0 1
1
0 1 0 146
2195
end_operator
begin_operator
goto p0 p88
1
0 1
1
0 1 0 147
2823
end_operator
begin_operator
goto p0 p90
1
0 1
1
0 1 0 148
3242
end_operator
begin_operator
goto p0 p95
1
0 1
1
0 1 0 149
4289
end_operator
begin_operator
goto p0 p97
1
0 1
1
0 1 0 150
4707
end_operator
begin_operator
goto p0 p99
1
0 1
1
0 1 0 151
5126
end_operator
begin_operator
goto p10 p0
1
0 1
1
0 1 1 0
2093
end_operator
begin_operator
goto p10 p11
1
0 1
1
0 1 1 5
209
end_operator
begin_operator
goto p10 p13
1
0 1
1
0 1 1 11
628
end_operator
begin_operator
goto p10 p34
1
0 1
1
0 1 1 85
296
end_operator
begin_operator
goto p10 p37
1
0 1
1
0 1 1 100
468
end_operator
begin_operator
goto p10 p61
1
0 1
1
0 1 1 133
468
end_operator
begin_operator
goto p10 p7
1
0 1
1
0 1 1 139
628
end_operator
begin_operator
goto p10 p8
1
0 1
1
0 1 1 143
419
end_operator
begin_operator
goto p10 p85
1
0 1
1
0 1 1 146
628
end_operator
begin_operator
goto p105 p0
1
0 1
1
0 1 2 0
1356
end_operator
begin_operator
goto p105 p106
1
0 1
1
0 1 2 3
209
end_operator
begin_operator
goto p105 p108
1
0 1
1
0 1 2 4
628
end_operator
begin_operator
goto p105 p153
1
0 1
1
0 1 2 19
592
end_operator
begin_operator
goto p105 p155
1
0 1
1
0 1 2 20
419
end_operator
begin_operator
goto p105 p158
1
0 1
1
0 1 2 21
764
end_operator
begin_operator
goto p105 p182
1
0 1
1
0 1 2 26
764
end_operator
begin_operator
goto p105 p31
1
0 1
1
0 1 2 75
662
end_operator
begin_operator
goto p105 p81
1
0 1
1
0 1 2 144
296
end_operator
begin_operator
goto p106 p0
1
0 1
1
0 1 3 0
1528
end_operator
begin_operator
goto p106 p105
1
0 1
1
0 1 3 2
209
end_operator
begin_operator
goto p106 p108
1
0 1
1
0 1 3 4
419
end_operator
begin_operator
goto p106 p155
1
0 1
1
0 1 3 20
468
end_operator
begin_operator
goto p106 p158
1
0 1
1
0 1 3 21
592
end_operator
begin_operator
goto p106 p182
1
0 1
1
0 1 3 26
662
end_operator
begin_operator
goto p106 p31
1
0 1
1
0 1 3 75
628
end_operator
begin_operator
goto p106 p81
1
0 1
1
0 1 3 144
209
end_operator
begin_operator
goto p106 p84
1
0 1
1
0 1 3 145
662
end_operator
begin_operator
goto p108 p0
1
0 1
1
0 1 4 0
1872
end_operator
begin_operator
goto p108 p105
1
0 1
1
0 1 4 2
628
end_operator
begin_operator
goto p108 p106
1
0 1
1
0 1 4 3
419
end_operator
begin_operator
goto p108 p135
1
0 1
1
0 1 4 12
468
end_operator
begin_operator
goto p108 p136
1
0 1
1
0 1 4 13
662
end_operator
begin_operator
goto p108 p158
1
0 1
1
0 1 4 21
419
end_operator
begin_operator
goto p108 p81
1
0 1
1
0 1 4 144
468
end_operator
begin_operator
goto p108 p84
1
0 1
1
0 1 4 145
296
end_operator
begin_operator
goto p108 p85
1
0 1
1
0 1 4 146
468
end_operator
begin_operator
goto p11 p0
1
0 1
1
0 1 5 0
2303
end_operator
begin_operator
goto p11 p10
1
0 1
1
0 1 5 1
209
end_operator
begin_operator
goto p11 p13
1
0 1
1
0 1 5 11
419
end_operator
begin_operator
goto p11 p34
1
0 1
1
0 1 5 85
468
end_operator
begin_operator
goto p11 p37
1
0 1
1
0 1 5 100
296
end_operator
begin_operator
goto p11 p61
1
0 1
1
0 1 5 133
419
end_operator
begin_operator
goto p11 p8
1
0 1
1
0 1 5 143
628
end_operator
begin_operator
goto p11 p84
1
0 1
1
0 1 5 145
764
end_operator
begin_operator
goto p11 p85
1
0 1
1
0 1 5 146
662
end_operator
begin_operator
goto p113 p0
1
0 1
1
0 1 6 0
2857
end_operator
begin_operator
goto p113 p115
1
0 1
1
0 1 6 7
419
end_operator
begin_operator
goto p113 p135
1
0 1
1
0 1 6 12
662
end_operator
begin_operator
goto p113 p136
1
0 1
1
0 1 6 13
468
end_operator
begin_operator
goto p113 p37
1
0 1
1
0 1 6 100
662
end_operator
begin_operator
goto p113 p61
1
0 1
1
0 1 6 133
592
end_operator
begin_operator
goto p113 p64
1
0 1
1
0 1 6 134
468
end_operator
begin_operator
goto p113 p88
1
0 1
1
0 1 6 147
209
end_operator
begin_operator
goto p113 p90
1
0 1
1
0 1 6 148
468
end_operator
begin_operator
goto p115 p0
1
0 1
1
0 1 7 0
3276
end_operator
begin_operator
goto p115 p113
1
0 1
1
0 1 7 6
419
end_operator
begin_operator
goto p115 p117
1
0 1
1
0 1 7 8
419
end_operator
begin_operator
goto p115 p143
1
0 1
1
0 1 7 14
662
end_operator
begin_operator
goto p115 p64
1
0 1
1
0 1 7 134
468
end_operator
begin_operator
goto p115 p66
1
0 1
1
0 1 7 135
468
end_operator
begin_operator
goto p115 p67
1
0 1
1
0 1 7 136
592
end_operator
begin_operator
goto p115 p88
1
0 1
1
0 1 7 147
468
end_operator
begin_operator
goto p115 p90
1
0 1
1
0 1 7 148
209
end_operator
begin_operator
goto p117 p0
1
0 1
1
0 1 8 0
3695
end_operator
begin_operator
goto p117 p115
1
0 1
1
0 1 8 7
419
end_operator
begin_operator
goto p117 p143
1
0 1
1
0 1 8 14
296
end_operator
begin_operator
goto p117 p169
1
0 1
1
0 1 8 23
592
end_operator
begin_operator
goto p117 p66
1
0 1
1
0 1 8 135
468
end_operator
begin_operator
goto p117 p67
1
0 1
1
0 1 8 136
419
end_operator
begin_operator
goto p117 p68
1
0 1
1
0 1 8 137
468
end_operator
begin_operator
goto p117 p69
1
0 1
1
0 1 8 138
592
end_operator
begin_operator
goto p117 p90
1
0 1
1
0 1 8 148
468
end_operator
begin_operator
goto p121 p0
1
0 1
1
0 1 9 0
4532
end_operator
begin_operator
goto p121 p123
1
0 1
1
0 1 9 10
419
end_operator
begin_operator
goto p121 p147
1
0 1
1
0 1 9 15
296
end_operator
begin_operator
goto p121 p169
1
0 1
1
0 1 9 23
592
end_operator
begin_operator
goto p121 p173
1
0 1
1
0 1 9 25
592
end_operator
begin_operator
goto p121 p71
1
0 1
1
0 1 9 140
419
end_operator
begin_operator
goto p121 p72
1
0 1
1
0 1 9 141
468
end_operator
begin_operator
goto p121 p95
1
0 1
1
0 1 9 149
296
end_operator
begin_operator
goto p121 p97
1
0 1
1
0 1 9 150
296
end_operator
begin_operator
goto p123 p0
1
0 1
1
0 1 10 0
4951
end_operator
begin_operator
goto p123 p121
1
0 1
1
0 1 10 9
419
end_operator
begin_operator
goto p123 p147
1
0 1
1
0 1 10 15
296
end_operator
begin_operator
goto p123 p149
1
0 1
1
0 1 10 16
296
end_operator
begin_operator
goto p123 p173
1
0 1
1
0 1 10 25
419
end_operator
begin_operator
goto p123 p72
1
0 1
1
0 1 10 141
468
end_operator
begin_operator
goto p123 p74
1
0 1
1
0 1 10 142
468
end_operator
begin_operator
goto p123 p97
1
0 1
1
0 1 10 150
296
end_operator
begin_operator
goto p123 p99
1
0 1
1
0 1 10 151
296
end_operator
begin_operator
goto p13 p0
1
0 1
1
0 1 11 0
2721
end_operator
begin_operator
goto p13 p10
1
0 1
1
0 1 11 1
628
end_operator
begin_operator
goto p13 p11
1
0 1
1
0 1 11 5
419
end_operator
begin_operator
goto p13 p15
1
0 1
1
0 1 11 17
419
end_operator
begin_operator
goto p13 p16
1
0 1
1
0 1 11 22
628
end_operator
begin_operator
goto p13 p37
1
0 1
1
0 1 11 100
296
end_operator
begin_operator
goto p13 p61
1
0 1
1
0 1 11 133
592
end_operator
begin_operator
goto p13 p64
1
0 1
1
0 1 11 134
468
end_operator
begin_operator
goto p13 p88
1
0 1
1
0 1 11 147
628
end_operator
begin_operator
goto p135 p0
1
0 1
1
0 1 12 0
2340
end_operator
begin_operator
goto p135 p108
1
0 1
1
0 1 12 4
468
end_operator
begin_operator
goto p135 p136
1
0 1
1
0 1 12 13
209
end_operator
begin_operator
goto p135 p158
1
0 1
1
0 1 12 21
468
end_operator
begin_operator
goto p135 p187
1
0 1
1
0 1 12 27
592
end_operator
begin_operator
goto p135 p211
1
0 1
1
0 1 12 36
662
end_operator
begin_operator
goto p135 p61
1
0 1
1
0 1 12 133
662
end_operator
begin_operator
goto p135 p84
1
0 1
1
0 1 12 145
468
end_operator
begin_operator
goto p135 p85
1
0 1
1
0 1 12 146
419
end_operator
begin_operator
goto p136 p0
1
0 1
1
0 1 13 0
2534
end_operator
begin_operator
goto p136 p113
1
0 1
1
0 1 13 6
468
end_operator
begin_operator
goto p136 p135
1
0 1
1
0 1 13 12
209
end_operator
begin_operator
goto p136 p187
1
0 1
1
0 1 13 27
468
end_operator
begin_operator
goto p136 p211
1
0 1
1
0 1 13 36
628
end_operator
begin_operator
goto p136 p61
1
0 1
1
0 1 13 133
628
end_operator
begin_operator
goto p136 p84
1
0 1
1
0 1 13 145
592
end_operator
begin_operator
goto p136 p85
1
0 1
1
0 1 13 146
468
end_operator
begin_operator
goto p136 p88
1
0 1
1
0 1 13 147
592
end_operator
begin_operator
goto p143 p0
1
0 1
1
0 1 14 0
3938
end_operator
begin_operator
goto p143 p117
1
0 1
1
0 1 14 8
296
end_operator
begin_operator
goto p143 p121
1
0 1
1
0 1 14 9
662
end_operator
begin_operator
goto p143 p169
1
0 1
1
0 1 14 23
296
end_operator
begin_operator
goto p143 p191
1
0 1
1
0 1 14 30
592
end_operator
begin_operator
goto p143 p194
1
0 1
1
0 1 14 31
468
end_operator
begin_operator
goto p143 p218
1
0 1
1
0 1 14 40
628
end_operator
begin_operator
goto p143 p68
1
0 1
1
0 1 14 137
628
end_operator
begin_operator
goto p143 p95
1
0 1
1
0 1 14 149
592
end_operator
begin_operator
goto p147 p0
1
0 1
1
0 1 15 0
4775
end_operator
begin_operator
goto p147 p121
1
0 1
1
0 1 15 9
296
end_operator
begin_operator
goto p147 p123
1
0 1
1
0 1 15 10
296
end_operator
begin_operator
goto p147 p149
1
0 1
1
0 1 15 16
419
end_operator
begin_operator
goto p147 p173
1
0 1
1
0 1 15 25
296
end_operator
begin_operator
goto p147 p196
1
0 1
1
0 1 15 32
468
end_operator
begin_operator
goto p147 p199
1
0 1
1
0 1 15 33
592
end_operator
begin_operator
goto p147 p95
1
0 1
1
0 1 15 149
592
end_operator
begin_operator
goto p147 p97
1
0 1
1
0 1 15 150
419
end_operator
begin_operator
goto p149 p0
1
0 1
1
0 1 16 0
5194
end_operator
begin_operator
goto p149 p121
1
0 1
1
0 1 16 9
662
end_operator
begin_operator
goto p149 p123
1
0 1
1
0 1 16 10
296
end_operator
begin_operator
goto p149 p147
1
0 1
1
0 1 16 15
419
end_operator
begin_operator
goto p149 p173
1
0 1
1
0 1 16 25
296
end_operator
begin_operator
goto p149 p199
1
0 1
1
0 1 16 33
419
end_operator
begin_operator
goto p149 p74
1
0 1
1
0 1 16 142
628
end_operator
begin_operator
goto p149 p97
1
0 1
1
0 1 16 150
592
end_operator
begin_operator
goto p149 p99
1
0 1
1
0 1 16 151
419
end_operator
begin_operator
goto p15 p0
1
0 1
1
0 1 17 0
3140
end_operator
begin_operator
goto p15 p13
1
0 1
1
0 1 17 11
419
end_operator
begin_operator
goto p15 p16
1
0 1
1
0 1 17 22
209
end_operator
begin_operator
goto p15 p17
1
0 1
1
0 1 17 24
419
end_operator
begin_operator
goto p15 p37
1
0 1
1
0 1 17 100
662
end_operator
begin_operator
goto p15 p64
1
0 1
1
0 1 17 134
468
end_operator
begin_operator
goto p15 p66
1
0 1
1
0 1 17 135
468
end_operator
begin_operator
goto p15 p67
1
0 1
1
0 1 17 136
592
end_operator
begin_operator
goto p15 p90
1
0 1
1
0 1 17 148
628
end_operator
begin_operator
goto p150 p0
1
0 1
1
0 1 18 0
1256
end_operator
begin_operator
goto p150 p105
1
0 1
1
0 1 18 2
1130
end_operator
begin_operator
goto p150 p153
1
0 1
1
0 1 18 19
628
end_operator
begin_operator
goto p150 p155
1
0 1
1
0 1 18 20
1047
end_operator
begin_operator
goto p150 p205
1
0 1
1
0 1 18 34
1130
end_operator
begin_operator
goto p150 p226
1
0 1
1
0 1 18 45
662
end_operator
begin_operator
goto p150 p253
1
0 1
1
0 1 18 58
1060
end_operator
begin_operator
goto p150 p301
1
0 1
1
0 1 18 72
1290
end_operator
begin_operator
goto p153 p0
1
0 1
1
0 1 19 0
1404
end_operator
begin_operator
goto p153 p10
1
0 1
1
0 1 19 1
1948
end_operator
begin_operator
goto p153 p105
1
0 1
1
0 1 19 2
592
end_operator
begin_operator
goto p153 p106
1
0 1
1
0 1 19 3
764
end_operator
begin_operator
goto p153 p108
1
0 1
1
0 1 19 4
1130
end_operator
begin_operator
goto p153 p11
1
0 1
1
0 1 19 5
2120
end_operator
begin_operator
goto p153 p113
1
0 1
1
0 1 19 6
2161
end_operator
begin_operator
goto p153 p115
1
0 1
1
0 1 19 7
2580
end_operator
begin_operator
goto p153 p117
1
0 1
1
0 1 19 8
2999
end_operator
begin_operator
goto p153 p121
1
0 1
1
0 1 19 9
3836
end_operator
begin_operator
goto p153 p123
1
0 1
1
0 1 19 10
4255
end_operator
begin_operator
goto p153 p13
1
0 1
1
0 1 19 11
2464
end_operator
begin_operator
goto p153 p135
1
0 1
1
0 1 19 12
1499
end_operator
begin_operator
goto p153 p136
1
0 1
1
0 1 19 13
1709
end_operator
begin_operator
goto p153 p143
1
0 1
1
0 1 19 14
3174
end_operator
begin_operator
goto p153 p147
1
0 1
1
0 1 19 15
4011
end_operator
begin_operator
goto p153 p149
1
0 1
1
0 1 19 16
4430
end_operator
begin_operator
goto p153 p15
1
0 1
1
0 1 19 17
2809
end_operator
begin_operator
goto p153 p150
1
0 1
1
0 1 19 18
628
end_operator
begin_operator
goto p153 p155
1
0 1
1
0 1 19 20
419
end_operator
begin_operator
goto p153 p158
1
0 1
1
0 1 19 21
1047
end_operator
begin_operator
goto p153 p16
1
0 1
1
0 1 19 22
3002
end_operator
begin_operator
goto p153 p169
1
0 1
1
0 1 19 23
3349
end_operator
begin_operator
goto p153 p17
1
0 1
1
0 1 19 24
3196
end_operator
begin_operator
goto p153 p173
1
0 1
1
0 1 19 25
4187
end_operator
begin_operator
goto p153 p182
1
0 1
1
0 1 19 26
871
end_operator
begin_operator
goto p153 p187
1
0 1
1
0 1 19 27
1918
end_operator
begin_operator
goto p153 p189
1
0 1
1
0 1 19 28
2337
end_operator
begin_operator
goto p153 p19
1
0 1
1
0 1 19 29
3584
end_operator
begin_operator
goto p153 p191
1
0 1
1
0 1 19 30
2755
end_operator
begin_operator
goto p153 p194
1
0 1
1
0 1 19 31
3383
end_operator
begin_operator
goto p153 p196
1
0 1
1
0 1 19 32
3802
end_operator
begin_operator
goto p153 p199
1
0 1
1
0 1 19 33
4430
end_operator
begin_operator
goto p153 p205
1
0 1
1
0 1 19 34
592
end_operator
begin_operator
goto p153 p21
1
0 1
1
0 1 19 35
3972
end_operator
begin_operator
goto p153 p211
1
0 1
1
0 1 19 36
1743
end_operator
begin_operator
goto p153 p213
1
0 1
1
0 1 19 37
2161
end_operator
begin_operator
goto p153 p214
1
0 1
1
0 1 19 38
2371
end_operator
begin_operator
goto p153 p216
1
0 1
1
0 1 19 39
2789
end_operator
begin_operator
goto p153 p218
1
0 1
1
0 1 19 40
3208
end_operator
begin_operator
goto p153 p22
1
0 1
1
0 1 19 41
4181
end_operator
begin_operator
goto p153 p220
1
0 1
1
0 1 19 42
3627
end_operator
begin_operator
goto p153 p222
1
0 1
1
0 1 19 43
4045
end_operator
begin_operator
goto p153 p223
1
0 1
1
0 1 19 44
4255
end_operator
begin_operator
goto p153 p226
1
0 1
1
0 1 19 45
764
end_operator
begin_operator
goto p153 p231
1
0 1
1
0 1 19 46
888
end_operator
begin_operator
goto p153 p233
1
0 1
1
0 1 19 47
1232
end_operator
begin_operator
goto p153 p234
1
0 1
1
0 1 19 48
1404
end_operator
begin_operator
goto p153 p236
1
0 1
1
0 1 19 49
1792
end_operator
begin_operator
goto p153 p238
1
0 1
1
0 1 19 50
2195
end_operator
begin_operator
goto p153 p24
1
0 1
1
0 1 19 51
4600
end_operator
begin_operator
goto p153 p240
1
0 1
1
0 1 19 52
2614
end_operator
begin_operator
goto p153 p243
1
0 1
1
0 1 19 53
3242
end_operator
begin_operator
goto p153 p244
1
0 1
1
0 1 19 54
3451
end_operator
begin_operator
goto p153 p246
1
0 1
1
0 1 19 55
3870
end_operator
begin_operator
goto p153 p248
1
0 1
1
0 1 19 56
4289
end_operator
begin_operator
goto p153 p249
1
0 1
1
0 1 19 57
4498
end_operator
begin_operator
goto p153 p253
1
0 1
1
0 1 19 58
837
end_operator
begin_operator
goto p153 p255
1
0 1
1
0 1 19 59
936
end_operator
begin_operator
goto p153 p256
1
0 1
1
0 1 19 60
1060
end_operator
begin_operator
goto p153 p262
1
0 1
1
0 1 19 61
2066
end_operator
begin_operator
goto p153 p267
1
0 1
1
0 1 19 62
3067
end_operator
begin_operator
goto p153 p273
1
0 1
1
0 1 19 63
4323
end_operator
begin_operator
goto p153 p279
1
0 1
1
0 1 19 64
1081
end_operator
begin_operator
goto p153 p283
1
0 1
1
0 1 19 65
1480
end_operator
begin_operator
goto p153 p284
1
0 1
1
0 1 19 66
1652
end_operator
begin_operator
goto p153 p288
1
0 1
1
0 1 19 67
2340
end_operator
begin_operator
goto p153 p289
1
0 1
1
0 1 19 68
2534
end_operator
begin_operator
goto p153 p293
1
0 1
1
0 1 19 69
3310
end_operator
begin_operator
goto p153 p297
1
0 1
1
0 1 19 70
4147
end_operator
begin_operator
goto p153 p299
1
0 1
1
0 1 19 71
4566
end_operator
begin_operator
goto p153 p301
1
0 1
1
0 1 19 72
1324
end_operator
begin_operator
goto p153 p303
1
0 1
1
0 1 19 73
1256
end_operator
begin_operator
goto p153 p309
1
0 1
1
0 1 19 74
1776
end_operator
begin_operator
goto p153 p31
1
0 1
1
0 1 19 75
1232
end_operator
begin_operator
goto p153 p314
1
0 1
1
0 1 19 76
2637
end_operator
begin_operator
goto p153 p319
1
0 1
1
0 1 19 77
3584
end_operator
begin_operator
goto p153 p320
1
0 1
1
0 1 19 78
3778
end_operator
begin_operator
goto p153 p323
1
0 1
1
0 1 19 79
4391
end_operator
begin_operator
goto p153 p325
1
0 1
1
0 1 19 80
1598
end_operator
begin_operator
goto p153 p333
1
0 1
1
0 1 19 81
1824
end_operator
begin_operator
goto p153 p336
1
0 1
1
0 1 19 82
2244
end_operator
begin_operator
goto p153 p338
1
0 1
1
0 1 19 83
2588
end_operator
begin_operator
goto p153 p339
1
0 1
1
0 1 19 84
2761
end_operator
begin_operator
goto p153 p34
1
0 1
1
0 1 19 85
1652
end_operator
begin_operator
goto p153 p341
1
0 1
1
0 1 19 86
3105
end_operator
begin_operator
goto p153 p342
1
0 1
1
0 1 19 87
3277
end_operator
begin_operator
goto p153 p344
1
0 1
1
0 1 19 88
3664
end_operator
begin_operator
goto p153 p346
1
0 1
1
0 1 19 89
4052
end_operator
begin_operator
goto p153 p347
1
0 1
1
0 1 19 90
4246
end_operator
begin_operator
goto p153 p349
1
0 1
1
0 1 19 91
4634
end_operator
begin_operator
goto p153 p351
1
0 1
1
0 1 19 92
1743
end_operator
begin_operator
goto p153 p353
1
0 1
1
0 1 19 93
1675
end_operator
begin_operator
goto p153 p354
1
0 1
1
0 1 19 94
1709
end_operator
begin_operator
goto p153 p357
1
0 1
1
0 1 19 95
1872
end_operator
begin_operator
goto p153 p358
1
0 1
1
0 1 19 96
1996
end_operator
begin_operator
goto p153 p360
1
0 1
1
0 1 19 97
2244
end_operator
begin_operator
goto p153 p365
1
0 1
1
0 1 19 98
3057
end_operator
begin_operator
goto p153 p368
1
0 1
1
0 1 19 99
3573
end_operator
begin_operator
goto p153 p37
1
0 1
1
0 1 19 100
2168
end_operator
begin_operator
goto p153 p370
1
0 1
1
0 1 19 101
3939
end_operator
begin_operator
goto p153 p373
1
0 1
1
0 1 19 102
4520
end_operator
begin_operator
goto p153 p375
1
0 1
1
0 1 19 103
1986
end_operator
begin_operator
goto p153 p377
1
0 1
1
0 1 19 104
1918
end_operator
begin_operator
goto p153 p380
1
0 1
1
0 1 19 105
1952
end_operator
begin_operator
goto p153 p381
1
0 1
1
0 1 19 106
1986
end_operator
begin_operator
goto p153 p386
1
0 1
1
0 1 19 107
2540
end_operator
begin_operator
goto p153 p388
1
0 1
1
0 1 19 108
2836
end_operator
begin_operator
goto p153 p389
1
0 1
1
0 1 19 109
3009
end_operator
begin_operator
goto p153 p392
1
0 1
1
0 1 19 110
3525
end_operator
begin_operator
goto p153 p394
1
0 1
1
0 1 19 111
3869
end_operator
begin_operator
goto p153 p396
1
0 1
1
0 1 19 112
4213
end_operator
begin_operator
goto p153 p397
1
0 1
1
0 1 19 113
4407
end_operator
begin_operator
goto p153 p399
1
0 1
1
0 1 19 114
4795
end_operator
begin_operator
goto p153 p400
1
0 1
1
0 1 19 115
2195
end_operator
begin_operator
goto p153 p401
1
0 1
1
0 1 19 116
2161
end_operator
begin_operator
goto p153 p403
1
0 1
1
0 1 19 117
2093
end_operator
begin_operator
goto p153 p405
1
0 1
1
0 1 19 118
2161
end_operator
begin_operator
goto p153 p407
1
0 1
1
0 1 19 119
2260
end_operator
begin_operator
goto p153 p408
1
0 1
1
0 1 19 120
2340
end_operator
begin_operator
goto p153 p410
1
0 1
1
0 1 19 121
2588
end_operator
begin_operator
goto p153 p412
1
0 1
1
0 1 19 122
2836
end_operator
begin_operator
goto p153 p414
1
0 1
1
0 1 19 123
3133
end_operator
begin_operator
goto p153 p415
1
0 1
1
0 1 19 124
3305
end_operator
begin_operator
goto p153 p416
1
0 1
1
0 1 19 125
3477
end_operator
begin_operator
goto p153 p418
1
0 1
1
0 1 19 126
3821
end_operator
begin_operator
goto p153 p420
1
0 1
1
0 1 19 127
4165
end_operator
begin_operator
goto p153 p423
1
0 1
1
0 1 19 128
4681
end_operator
begin_operator
goto p153 p424
1
0 1
1
0 1 19 129
4875
end_operator
begin_operator
goto p153 p45
1
0 1
1
0 1 19 130
3729
end_operator
begin_operator
goto p153 p48
1
0 1
1
0 1 19 131
4357
end_operator
begin_operator
goto p153 p5
1
0 1
1
0 1 19 132
1324
end_operator
begin_operator
goto p153 p61
1
0 1
1
0 1 19 133
1872
end_operator
begin_operator
goto p153 p64
1
0 1
1
0 1 19 134
2454
end_operator
begin_operator
goto p153 p66
1
0 1
1
0 1 19 135
2857
end_operator
begin_operator
goto p153 p67
1
0 1
1
0 1 19 136
3067
end_operator
begin_operator
goto p153 p68
1
0 1
1
0 1 19 137
3276
end_operator
begin_operator
goto p153 p69
1
0 1
1
0 1 19 138
3485
end_operator
begin_operator
goto p153 p7
1
0 1
1
0 1 19 139
1528
end_operator
begin_operator
goto p153 p71
1
0 1
1
0 1 19 140
3904
end_operator
begin_operator
goto p153 p72
1
0 1
1
0 1 19 141
4113
end_operator
begin_operator
goto p153 p74
1
0 1
1
0 1 19 142
4532
end_operator
begin_operator
goto p153 p8
1
0 1
1
0 1 19 143
1652
end_operator
begin_operator
goto p153 p81
1
0 1
1
0 1 19 144
888
end_operator
begin_operator
goto p153 p84
1
0 1
1
0 1 19 145
1404
end_operator
begin_operator
goto p153 p85
1
0 1
1
0 1 19 146
1598
end_operator
begin_operator
goto p153 p88
1
0 1
1
0 1 19 147
2195
end_operator
begin_operator
goto p153 p90
1
0 1
1
0 1 19 148
2614
end_operator
begin_operator
goto p153 p95
1
0 1
1
0 1 19 149
3661
end_operator
begin_operator
goto p153 p97
1
0 1
1
0 1 19 150
4079
end_operator
begin_operator
goto p153 p99
1
0 1
1
0 1 19 151
4498
end_operator
begin_operator
goto p155 p0
1
0 1
1
0 1 20 0
1652
end_operator
begin_operator
goto p155 p105
1
0 1
1
0 1 20 2
419
end_operator
begin_operator
goto p155 p106
1
0 1
1
0 1 20 3
468
end_operator
begin_operator
goto p155 p153
1
0 1
1
0 1 20 19
419
end_operator
begin_operator
goto p155 p158
1
0 1
1
0 1 20 21
628
end_operator
begin_operator
goto p155 p182
1
0 1
1
0 1 20 26
468
end_operator
begin_operator
goto p155 p205
1
0 1
1
0 1 20 34
419
end_operator
begin_operator
goto p155 p231
1
0 1
1
0 1 20 46
662
end_operator
begin_operator
goto p155 p81
1
0 1
1
0 1 20 144
662
end_operator
begin_operator
goto p158 p0
1
0 1
1
0 1 21 0
2120
end_operator
begin_operator
goto p158 p106
1
0 1
1
0 1 21 3
592
end_operator
begin_operator
goto p158 p108
1
0 1
1
0 1 21 4
419
end_operator
begin_operator
goto p158 p135
1
0 1
1
0 1 21 12
468
end_operator
begin_operator
goto p158 p155
1
0 1
1
0 1 21 20
628
end_operator
begin_operator
goto p158 p182
1
0 1
1
0 1 21 26
296
end_operator
begin_operator
goto p158 p233
1
0 1
1
0 1 21 47
628
end_operator
begin_operator
goto p158 p234
1
0 1
1
0 1 21 48
662
end_operator
begin_operator
goto p158 p84
1
0 1
1
0 1 21 145
662
end_operator
begin_operator
goto p16 p0
1
0 1
1
0 1 22 0
3349
end_operator
begin_operator
goto p16 p13
1
0 1
1
0 1 22 11
628
end_operator
begin_operator
goto p16 p15
1
0 1
1
0 1 22 17
209
end_operator
begin_operator
goto p16 p17
1
0 1
1
0 1 22 24
209
end_operator
begin_operator
goto p16 p19
1
0 1
1
0 1 22 29
628
end_operator
begin_operator
goto p16 p64
1
0 1
1
0 1 22 134
592
end_operator
begin_operator
goto p16 p66
1
0 1
1
0 1 22 135
419
end_operator
begin_operator
goto p16 p67
1
0 1
1
0 1 22 136
468
end_operator
begin_operator
goto p16 p68
1
0 1
1
0 1 22 137
592
end_operator
begin_operator
goto p169 p0
1
0 1
1
0 1 23 0
4181
end_operator
begin_operator
goto p169 p117
1
0 1
1
0 1 23 8
592
end_operator
begin_operator
goto p169 p121
1
0 1
1
0 1 23 9
592
end_operator
begin_operator
goto p169 p143
1
0 1
1
0 1 23 14
296
end_operator
begin_operator
goto p169 p194
1
0 1
1
0 1 23 31
209
end_operator
begin_operator
goto p169 p196
1
0 1
1
0 1 23 32
468
end_operator
begin_operator
goto p169 p218
1
0 1
1
0 1 23 40
468
end_operator
begin_operator
goto p169 p220
1
0 1
1
0 1 23 42
468
end_operator
begin_operator
goto p169 p244
1
0 1
1
0 1 23 54
628
end_operator
begin_operator
goto p17 p0
1
0 1
1
0 1 24 0
3559
end_operator
begin_operator
goto p17 p15
1
0 1
1
0 1 24 17
419
end_operator
begin_operator
goto p17 p16
1
0 1
1
0 1 24 22
209
end_operator
begin_operator
goto p17 p19
1
0 1
1
0 1 24 29
419
end_operator
begin_operator
goto p17 p45
1
0 1
1
0 1 24 130
662
end_operator
begin_operator
goto p17 p66
1
0 1
1
0 1 24 135
468
end_operator
begin_operator
goto p17 p67
1
0 1
1
0 1 24 136
419
end_operator
begin_operator
goto p17 p68
1
0 1
1
0 1 24 137
468
end_operator
begin_operator
goto p17 p69
1
0 1
1
0 1 24 138
592
end_operator
begin_operator
goto p173 p0
1
0 1
1
0 1 25 0
5019
end_operator
begin_operator
goto p173 p121
1
0 1
1
0 1 25 9
592
end_operator
begin_operator
goto p173 p123
1
0 1
1
0 1 25 10
419
end_operator
begin_operator
goto p173 p147
1
0 1
1
0 1 25 15
296
end_operator
begin_operator
goto p173 p149
1
0 1
1
0 1 25 16
296
end_operator
begin_operator
goto p173 p196
1
0 1
1
0 1 25 32
468
end_operator
begin_operator
goto p173 p199
1
0 1
1
0 1 25 33
296
end_operator
begin_operator
goto p173 p222
1
0 1
1
0 1 25 43
468
end_operator
begin_operator
goto p173 p223
1
0 1
1
0 1 25 44
419
end_operator
begin_operator
goto p182 p0
1
0 1
1
0 1 26 0
2072
end_operator
begin_operator
goto p182 p106
1
0 1
1
0 1 26 3
662
end_operator
begin_operator
goto p182 p155
1
0 1
1
0 1 26 20
468
end_operator
begin_operator
goto p182 p158
1
0 1
1
0 1 26 21
296
end_operator
begin_operator
goto p182 p205
1
0 1
1
0 1 26 34
468
end_operator
begin_operator
goto p182 p231
1
0 1
1
0 1 26 46
468
end_operator
begin_operator
goto p182 p233
1
0 1
1
0 1 26 47
468
end_operator
begin_operator
goto p182 p234
1
0 1
1
0 1 26 48
592
end_operator
begin_operator
goto p182 p256
1
0 1
1
0 1 26 60
662
end_operator
begin_operator
goto p187 p0
1
0 1
1
0 1 27 0
2933
end_operator
begin_operator
goto p187 p135
1
0 1
1
0 1 27 12
592
end_operator
begin_operator
goto p187 p136
1
0 1
1
0 1 27 13
468
end_operator
begin_operator
goto p187 p189
1
0 1
1
0 1 27 28
419
end_operator
begin_operator
goto p187 p211
1
0 1
1
0 1 27 36
296
end_operator
begin_operator
goto p187 p213
1
0 1
1
0 1 27 37
296
end_operator
begin_operator
goto p187 p214
1
0 1
1
0 1 27 38
468
end_operator
begin_operator
goto p187 p236
1
0 1
1
0 1 27 49
468
end_operator
begin_operator
goto p187 p238
1
0 1
1
0 1 27 50
468
end_operator
begin_operator
goto p189 p0
1
0 1
1
0 1 28 0
3277
end_operator
begin_operator
goto p189 p115
1
0 1
1
0 1 28 7
662
end_operator
begin_operator
goto p189 p187
1
0 1
1
0 1 28 27
419
end_operator
begin_operator
goto p189 p191
1
0 1
1
0 1 28 30
419
end_operator
begin_operator
goto p189 p213
1
0 1
1
0 1 28 37
296
end_operator
begin_operator
goto p189 p214
1
0 1
1
0 1 28 38
209
end_operator
begin_operator
goto p189 p216
1
0 1
1
0 1 28 39
468
end_operator
begin_operator
goto p189 p238
1
0 1
1
0 1 28 50
468
end_operator
begin_operator
goto p189 p240
1
0 1
1
0 1 28 52
468
end_operator
begin_operator
goto p19 p0
1
0 1
1
0 1 29 0
3977
end_operator
begin_operator
goto p19 p17
1
0 1
1
0 1 29 24
419
end_operator
begin_operator
goto p19 p21
1
0 1
1
0 1 29 35
419
end_operator
begin_operator
goto p19 p22
1
0 1
1
0 1 29 41
628
end_operator
begin_operator
goto p19 p45
1
0 1
1
0 1 29 130
296
end_operator
begin_operator
goto p19 p67
1
0 1
1
0 1 29 136
592
end_operator
begin_operator
goto p19 p68
1
0 1
1
0 1 29 137
468
end_operator
begin_operator
goto p19 p69
1
0 1
1
0 1 29 138
419
end_operator
begin_operator
goto p19 p71
1
0 1
1
0 1 29 140
592
end_operator
begin_operator
goto p191 p0
1
0 1
1
0 1 30 0
3664
end_operator
begin_operator
goto p191 p143
1
0 1
1
0 1 30 14
592
end_operator
begin_operator
goto p191 p189
1
0 1
1
0 1 30 28
419
end_operator
begin_operator
goto p191 p194
1
0 1
1
0 1 30 31
628
end_operator
begin_operator
goto p191 p214
1
0 1
1
0 1 30 38
468
end_operator
begin_operator
goto p191 p216
1
0 1
1
0 1 30 39
209
end_operator
begin_operator
goto p191 p218
1
0 1
1
0 1 30 40
468
end_operator
begin_operator
goto p191 p240
1
0 1
1
0 1 30 52
468
end_operator
begin_operator
goto p191 p243
1
0 1
1
0 1 30 53
592
end_operator
begin_operator
goto p194 p0
1
0 1
1
0 1 31 0
4246
end_operator
begin_operator
goto p194 p143
1
0 1
1
0 1 31 14
468
end_operator
begin_operator
goto p194 p169
1
0 1
1
0 1 31 23
209
end_operator
begin_operator
goto p194 p196
1
0 1
1
0 1 31 32
419
end_operator
begin_operator
goto p194 p218
1
0 1
1
0 1 31 40
296
end_operator
begin_operator
goto p194 p220
1
0 1
1
0 1 31 42
296
end_operator
begin_operator
goto p194 p243
1
0 1
1
0 1 31 53
468
end_operator
begin_operator
goto p194 p244
1
0 1
1
0 1 31 54
419
end_operator
begin_operator
goto p194 p246
1
0 1
1
0 1 31 55
592
end_operator
begin_operator
goto p196 p0
1
0 1
1
0 1 32 0
4634
end_operator
begin_operator
goto p196 p147
1
0 1
1
0 1 32 15
468
end_operator
begin_operator
goto p196 p169
1
0 1
1
0 1 32 23
468
end_operator
begin_operator
goto p196 p173
1
0 1
1
0 1 32 25
468
end_operator
begin_operator
goto p196 p194
1
0 1
1
0 1 32 31
419
end_operator
begin_operator
goto p196 p220
1
0 1
1
0 1 32 42
296
end_operator
begin_operator
goto p196 p222
1
0 1
1
0 1 32 43
296
end_operator
begin_operator
goto p196 p223
1
0 1
1
0 1 32 44
468
end_operator
begin_operator
goto p196 p246
1
0 1
1
0 1 32 55
419
end_operator
begin_operator
goto p199 p0
1
0 1
1
0 1 33 0
5262
end_operator
begin_operator
goto p199 p147
1
0 1
1
0 1 33 15
592
end_operator
begin_operator
goto p199 p149
1
0 1
1
0 1 33 16
419
end_operator
begin_operator
goto p199 p173
1
0 1
1
0 1 33 25
296
end_operator
begin_operator
goto p199 p196
1
0 1
1
0 1 33 32
628
end_operator
begin_operator
goto p199 p222
1
0 1
1
0 1 33 43
468
end_operator
begin_operator
goto p199 p223
1
0 1
1
0 1 33 44
296
end_operator
begin_operator
goto p199 p248
1
0 1
1
0 1 33 56
468
end_operator
begin_operator
goto p199 p249
1
0 1
1
0 1 33 57
419
end_operator
begin_operator
goto p205 p0
1
0 1
1
0 1 34 0
1996
end_operator
begin_operator
goto p205 p153
1
0 1
1
0 1 34 19
592
end_operator
begin_operator
goto p205 p155
1
0 1
1
0 1 34 20
419
end_operator
begin_operator
goto p205 p182
1
0 1
1
0 1 34 26
468
end_operator
begin_operator
goto p205 p231
1
0 1
1
0 1 34 46
296
end_operator
begin_operator
goto p205 p253
1
0 1
1
0 1 34 58
592
end_operator
begin_operator
goto p205 p255
1
0 1
1
0 1 34 59
419
end_operator
begin_operator
goto p205 p256
1
0 1
1
0 1 34 60
468
end_operator
begin_operator
goto p205 p279
1
0 1
1
0 1 34 64
662
end_operator
begin_operator
goto p21 p0
1
0 1
1
0 1 35 0
4396
end_operator
begin_operator
goto p21 p19
1
0 1
1
0 1 35 29
419
end_operator
begin_operator
goto p21 p22
1
0 1
1
0 1 35 41
209
end_operator
begin_operator
goto p21 p24
1
0 1
1
0 1 35 51
628
end_operator
begin_operator
goto p21 p45
1
0 1
1
0 1 35 130
296
end_operator
begin_operator
goto p21 p48
1
0 1
1
0 1 35 131
468
end_operator
begin_operator
goto p21 p69
1
0 1
1
0 1 35 138
592
end_operator
begin_operator
goto p21 p71
1
0 1
1
0 1 35 140
419
end_operator
begin_operator
goto p21 p72
1
0 1
1
0 1 35 141
468
end_operator
begin_operator
goto p211 p0
1
0 1
1
0 1 36 0
2885
end_operator
begin_operator
goto p211 p136
1
0 1
1
0 1 36 13
628
end_operator
begin_operator
goto p211 p187
1
0 1
1
0 1 36 27
296
end_operator
begin_operator
goto p211 p213
1
0 1
1
0 1 36 37
419
end_operator
begin_operator
goto p211 p214
1
0 1
1
0 1 36 38
628
end_operator
begin_operator
goto p211 p234
1
0 1
1
0 1 36 48
468
end_operator
begin_operator
goto p211 p236
1
0 1
1
0 1 36 49
209
end_operator
begin_operator
goto p211 p238
1
0 1
1
0 1 36 50
468
end_operator
begin_operator
goto p211 p262
1
0 1
1
0 1 36 61
468
end_operator
begin_operator
goto p213 p0
1
0 1
1
0 1 37 0
3229
end_operator
begin_operator
goto p213 p187
1
0 1
1
0 1 37 27
296
end_operator
begin_operator
goto p213 p189
1
0 1
1
0 1 37 28
296
end_operator
begin_operator
goto p213 p211
1
0 1
1
0 1 37 36
419
end_operator
begin_operator
goto p213 p214
1
0 1
1
0 1 37 38
209
end_operator
begin_operator
goto p213 p236
1
0 1
1
0 1 37 49
468
end_operator
begin_operator
goto p213 p238
1
0 1
1
0 1 37 50
209
end_operator
begin_operator
goto p213 p240
1
0 1
1
0 1 37 52
468
end_operator
begin_operator
goto p213 p262
1
0 1
1
0 1 37 61
468
end_operator
begin_operator
goto p214 p0
1
0 1
1
0 1 38 0
3401
end_operator
begin_operator
goto p214 p187
1
0 1
1
0 1 38 27
468
end_operator
begin_operator
goto p214 p189
1
0 1
1
0 1 38 28
209
end_operator
begin_operator
goto p214 p191
1
0 1
1
0 1 38 30
468
end_operator
begin_operator
goto p214 p213
1
0 1
1
0 1 38 37
209
end_operator
begin_operator
goto p214 p216
1
0 1
1
0 1 38 39
419
end_operator
begin_operator
goto p214 p238
1
0 1
1
0 1 38 50
296
end_operator
begin_operator
goto p214 p240
1
0 1
1
0 1 38 52
296
end_operator
begin_operator
goto p214 p262
1
0 1
1
0 1 38 61
592
end_operator
begin_operator
goto p216 p0
1
0 1
1
0 1 39 0
3745
end_operator
begin_operator
goto p216 p189
1
0 1
1
0 1 39 28
468
end_operator
begin_operator
goto p216 p191
1
0 1
1
0 1 39 30
209
end_operator
begin_operator
goto p216 p213
1
0 1
1
0 1 39 37
628
end_operator
begin_operator
goto p216 p214
1
0 1
1
0 1 39 38
419
end_operator
begin_operator
goto p216 p218
1
0 1
1
0 1 39 40
419
end_operator
begin_operator
goto p216 p240
1
0 1
1
0 1 39 52
296
end_operator
begin_operator
goto p216 p243
1
0 1
1
0 1 39 53
468
end_operator
begin_operator
goto p216 p267
1
0 1
1
0 1 39 62
468
end_operator
begin_operator
goto p218 p0
1
0 1
1
0 1 40 0
4133
end_operator
begin_operator
goto p218 p169
1
0 1
1
0 1 40 23
468
end_operator
begin_operator
goto p218 p191
1
0 1
1
0 1 40 30
468
end_operator
begin_operator
goto p218 p194
1
0 1
1
0 1 40 31
296
end_operator
begin_operator
goto p218 p216
1
0 1
1
0 1 40 39
419
end_operator
begin_operator
goto p218 p220
1
0 1
1
0 1 40 42
419
end_operator
begin_operator
goto p218 p243
1
0 1
1
0 1 40 53
209
end_operator
begin_operator
goto p218 p244
1
0 1
1
0 1 40 54
296
end_operator
begin_operator
goto p218 p267
1
0 1
1
0 1 40 62
468
end_operator
begin_operator
goto p22 p0
1
0 1
1
0 1 41 0
4605
end_operator
begin_operator
goto p22 p19
1
0 1
1
0 1 41 29
628
end_operator
begin_operator
goto p22 p21
1
0 1
1
0 1 41 35
209
end_operator
begin_operator
goto p22 p24
1
0 1
1
0 1 41 51
419
end_operator
begin_operator
goto p22 p45
1
0 1
1
0 1 41 130
468
end_operator
begin_operator
goto p22 p48
1
0 1
1
0 1 41 131
296
end_operator
begin_operator
goto p22 p71
1
0 1
1
0 1 41 140
468
end_operator
begin_operator
goto p22 p72
1
0 1
1
0 1 41 141
419
end_operator
begin_operator
goto p22 p74
1
0 1
1
0 1 41 142
592
end_operator
begin_operator
goto p220 p0
1
0 1
1
0 1 42 0
4520
end_operator
begin_operator
goto p220 p169
1
0 1
1
0 1 42 23
468
end_operator
begin_operator
goto p220 p194
1
0 1
1
0 1 42 31
296
end_operator
begin_operator
goto p220 p196
1
0 1
1
0 1 42 32
296
end_operator
begin_operator
goto p220 p218
1
0 1
1
0 1 42 40
419
end_operator
begin_operator
goto p220 p222
1
0 1
1
0 1 42 43
419
end_operator
begin_operator
goto p220 p243
1
0 1
1
0 1 42 53
468
end_operator
begin_operator
goto p220 p244
1
0 1
1
0 1 42 54
296
end_operator
begin_operator
goto p220 p246
1
0 1
1
0 1 42 55
296
end_operator
begin_operator
goto p222 p0
1
0 1
1
0 1 43 0
4908
end_operator
begin_operator
goto p222 p196
1
0 1
1
0 1 43 32
296
end_operator
begin_operator
goto p222 p199
1
0 1
1
0 1 43 33
468
end_operator
begin_operator
goto p222 p220
1
0 1
1
0 1 43 42
419
end_operator
begin_operator
goto p222 p223
1
0 1
1
0 1 43 44
209
end_operator
begin_operator
goto p222 p246
1
0 1
1
0 1 43 55
296
end_operator
begin_operator
goto p222 p248
1
0 1
1
0 1 43 56
296
end_operator
begin_operator
goto p222 p249
1
0 1
1
0 1 43 57
468
end_operator
begin_operator
goto p222 p273
1
0 1
1
0 1 43 63
468
end_operator
begin_operator
goto p223 p0
1
0 1
1
0 1 44 0
5102
end_operator
begin_operator
goto p223 p173
1
0 1
1
0 1 44 25
419
end_operator
begin_operator
goto p223 p196
1
0 1
1
0 1 44 32
468
end_operator
begin_operator
goto p223 p199
1
0 1
1
0 1 44 33
296
end_operator
begin_operator
goto p223 p222
1
0 1
1
0 1 44 43
209
end_operator
begin_operator
goto p223 p246
1
0 1
1
0 1 44 55
468
end_operator
begin_operator
goto p223 p248
1
0 1
1
0 1 44 56
209
end_operator
begin_operator
goto p223 p249
1
0 1
1
0 1 44 57
296
end_operator
begin_operator
goto p223 p273
1
0 1
1
0 1 44 63
419
end_operator
begin_operator
goto p226 p0
1
0 1
1
0 1 45 0
1918
end_operator
begin_operator
goto p226 p150
1
0 1
1
0 1 45 18
662
end_operator
begin_operator
goto p226 p153
1
0 1
1
0 1 45 19
764
end_operator
begin_operator
goto p226 p205
1
0 1
1
0 1 45 34
871
end_operator
begin_operator
goto p226 p253
1
0 1
1
0 1 45 58
468
end_operator
begin_operator
goto p226 p279
1
0 1
1
0 1 45 64
764
end_operator
begin_operator
goto p226 p301
1
0 1
1
0 1 45 72
628
end_operator
begin_operator
goto p226 p303
1
0 1
1
0 1 45 73
764
end_operator
begin_operator
goto p226 p325
1
0 1
1
0 1 45 80
871
end_operator
begin_operator
goto p231 p0
1
0 1
1
0 1 46 0
2292
end_operator
begin_operator
goto p231 p182
1
0 1
1
0 1 46 26
468
end_operator
begin_operator
goto p231 p205
1
0 1
1
0 1 46 34
296
end_operator
begin_operator
goto p231 p233
1
0 1
1
0 1 46 47
419
end_operator
begin_operator
goto p231 p234
1
0 1
1
0 1 46 48
628
end_operator
begin_operator
goto p231 p255
1
0 1
1
0 1 46 59
296
end_operator
begin_operator
goto p231 p256
1
0 1
1
0 1 46 60
209
end_operator
begin_operator
goto p231 p279
1
0 1
1
0 1 46 64
592
end_operator
begin_operator
goto p231 p283
1
0 1
1
0 1 46 65
592
end_operator
begin_operator
goto p233 p0
1
0 1
1
0 1 47 0
2540
end_operator
begin_operator
goto p233 p158
1
0 1
1
0 1 47 21
628
end_operator
begin_operator
goto p233 p182
1
0 1
1
0 1 47 26
468
end_operator
begin_operator
goto p233 p231
1
0 1
1
0 1 47 46
419
end_operator
begin_operator
goto p233 p234
1
0 1
1
0 1 47 48
209
end_operator
begin_operator
goto p233 p236
1
0 1
1
0 1 47 49
628
end_operator
begin_operator
goto p233 p256
1
0 1
1
0 1 47 60
468
end_operator
begin_operator
goto p233 p283
1
0 1
1
0 1 47 65
419
end_operator
begin_operator
goto p233 p284
1
0 1
1
0 1 47 66
468
end_operator
begin_operator
goto p234 p0
1
0 1
1
0 1 48 0
2664
end_operator
begin_operator
goto p234 p182
1
0 1
1
0 1 48 26
592
end_operator
begin_operator
goto p234 p211
1
0 1
1
0 1 48 36
468
end_operator
begin_operator
goto p234 p231
1
0 1
1
0 1 48 46
628
end_operator
begin_operator
goto p234 p233
1
0 1
1
0 1 48 47
209
end_operator
begin_operator
goto p234 p236
1
0 1
1
0 1 48 49
419
end_operator
begin_operator
goto p234 p283
1
0 1
1
0 1 48 65
468
end_operator
begin_operator
goto p234 p284
1
0 1
1
0 1 48 66
419
end_operator
begin_operator
goto p234 p309
1
0 1
1
0 1 48 74
628
end_operator
begin_operator
goto p236 p0
1
0 1
1
0 1 49 0
3009
end_operator
begin_operator
goto p236 p187
1
0 1
1
0 1 49 27
468
end_operator
begin_operator
goto p236 p211
1
0 1
1
0 1 49 36
209
end_operator
begin_operator
goto p236 p213
1
0 1
1
0 1 49 37
468
end_operator
begin_operator
goto p236 p234
1
0 1
1
0 1 49 48
419
end_operator
begin_operator
goto p236 p238
1
0 1
1
0 1 49 50
419
end_operator
begin_operator
goto p236 p262
1
0 1
1
0 1 49 61
296
end_operator
begin_operator
goto p236 p284
1
0 1
1
0 1 49 66
592
end_operator
begin_operator
goto p236 p288
1
0 1
1
0 1 49 67
592
end_operator
begin_operator
goto p238 p0
1
0 1
1
0 1 50 0
3353
end_operator
begin_operator
goto p238 p187
1
0 1
1
0 1 50 27
468
end_operator
begin_operator
goto p238 p213
1
0 1
1
0 1 50 37
209
end_operator
begin_operator
goto p238 p214
1
0 1
1
0 1 50 38
296
end_operator
begin_operator
goto p238 p236
1
0 1
1
0 1 50 49
419
end_operator
begin_operator
goto p238 p240
1
0 1
1
0 1 50 52
419
end_operator
begin_operator
goto p238 p262
1
0 1
1
0 1 50 61
296
end_operator
begin_operator
goto p238 p288
1
0 1
1
0 1 50 67
419
end_operator
begin_operator
goto p238 p289
1
0 1
1
0 1 50 68
468
end_operator
begin_operator
goto p24 p0
1
0 1
1
0 1 51 0
5024
end_operator
begin_operator
goto p24 p21
1
0 1
1
0 1 51 35
628
end_operator
begin_operator
goto p24 p22
1
0 1
1
0 1 51 41
419
end_operator
begin_operator
goto p24 p48
1
0 1
1
0 1 51 131
296
end_operator
begin_operator
goto p24 p71
1
0 1
1
0 1 51 140
764
end_operator
begin_operator
goto p24 p72
1
0 1
1
0 1 51 141
592
end_operator
begin_operator
goto p24 p74
1
0 1
1
0 1 51 142
419
end_operator
begin_operator
goto p24 p97
1
0 1
1
0 1 51 150
764
end_operator
begin_operator
goto p24 p99
1
0 1
1
0 1 51 151
628
end_operator
begin_operator
goto p240 p0
1
0 1
1
0 1 52 0
3697
end_operator
begin_operator
goto p240 p189
1
0 1
1
0 1 52 28
468
end_operator
begin_operator
goto p240 p191
1
0 1
1
0 1 52 30
468
end_operator
begin_operator
goto p240 p213
1
0 1
1
0 1 52 37
468
end_operator
begin_operator
goto p240 p214
1
0 1
1
0 1 52 38
296
end_operator
begin_operator
goto p240 p216
1
0 1
1
0 1 52 39
296
end_operator
begin_operator
goto p240 p238
1
0 1
1
0 1 52 50
419
end_operator
begin_operator
goto p240 p267
1
0 1
1
0 1 52 62
468
end_operator
begin_operator
goto p240 p289
1
0 1
1
0 1 52 68
468
end_operator
begin_operator
goto p243 p0
1
0 1
1
0 1 53 0
4213
end_operator
begin_operator
goto p243 p191
1
0 1
1
0 1 53 30
592
end_operator
begin_operator
goto p243 p194
1
0 1
1
0 1 53 31
468
end_operator
begin_operator
goto p243 p216
1
0 1
1
0 1 53 39
468
end_operator
begin_operator
goto p243 p218
1
0 1
1
0 1 53 40
209
end_operator
begin_operator
goto p243 p220
1
0 1
1
0 1 53 42
468
end_operator
begin_operator
goto p243 p244
1
0 1
1
0 1 53 54
209
end_operator
begin_operator
goto p243 p267
1
0 1
1
0 1 53 62
296
end_operator
begin_operator
goto p243 p293
1
0 1
1
0 1 53 69
419
end_operator
begin_operator
goto p244 p0
1
0 1
1
0 1 54 0
4407
end_operator
begin_operator
goto p244 p194
1
0 1
1
0 1 54 31
419
end_operator
begin_operator
goto p244 p196
1
0 1
1
0 1 54 32
592
end_operator
begin_operator
goto p244 p218
1
0 1
1
0 1 54 40
296
end_operator
begin_operator
goto p244 p220
1
0 1
1
0 1 54 42
296
end_operator
begin_operator
goto p244 p243
1
0 1
1
0 1 54 53
209
end_operator
begin_operator
goto p244 p246
1
0 1
1
0 1 54 55
419
end_operator
begin_operator
goto p244 p267
1
0 1
1
0 1 54 62
468
end_operator
begin_operator
goto p244 p293
1
0 1
1
0 1 54 69
468
end_operator
begin_operator
goto p246 p0
1
0 1
1
0 1 55 0
4795
end_operator
begin_operator
goto p246 p196
1
0 1
1
0 1 55 32
419
end_operator
begin_operator
goto p246 p220
1
0 1
1
0 1 55 42
296
end_operator
begin_operator
goto p246 p222
1
0 1
1
0 1 55 43
296
end_operator
begin_operator
goto p246 p223
1
0 1
1
0 1 55 44
468
end_operator
begin_operator
goto p246 p244
1
0 1
1
0 1 55 54
419
end_operator
begin_operator
goto p246 p248
1
0 1
1
0 1 55 56
419
end_operator
begin_operator
goto p246 p273
1
0 1
1
0 1 55 63
468
end_operator
begin_operator
goto p246 p297
1
0 1
1
0 1 55 70
468
end_operator
begin_operator
goto p248 p0
1
0 1
1
0 1 56 0
5182
end_operator
begin_operator
goto p248 p199
1
0 1
1
0 1 56 33
468
end_operator
begin_operator
goto p248 p222
1
0 1
1
0 1 56 43
296
end_operator
begin_operator
goto p248 p223
1
0 1
1
0 1 56 44
209
end_operator
begin_operator
goto p248 p246
1
0 1
1
0 1 56 55
419
end_operator
begin_operator
goto p248 p249
1
0 1
1
0 1 56 57
209
end_operator
begin_operator
goto p248 p273
1
0 1
1
0 1 56 63
209
end_operator
begin_operator
goto p248 p297
1
0 1
1
0 1 56 70
468
end_operator
begin_operator
goto p248 p299
1
0 1
1
0 1 56 71
468
end_operator
begin_operator
goto p249 p0
1
0 1
1
0 1 57 0
5376
end_operator
begin_operator
goto p249 p199
1
0 1
1
0 1 57 33
419
end_operator
begin_operator
goto p249 p222
1
0 1
1
0 1 57 43
468
end_operator
begin_operator
goto p249 p223
1
0 1
1
0 1 57 44
296
end_operator
begin_operator
goto p249 p246
1
0 1
1
0 1 57 55
628
end_operator
begin_operator
goto p249 p248
1
0 1
1
0 1 57 56
209
end_operator
begin_operator
goto p249 p273
1
0 1
1
0 1 57 63
296
end_operator
begin_operator
goto p249 p297
1
0 1
1
0 1 57 70
592
end_operator
begin_operator
goto p249 p299
1
0 1
1
0 1 57 71
419
end_operator
begin_operator
goto p253 p0
1
0 1
1
0 1 58 0
2195
end_operator
begin_operator
goto p253 p205
1
0 1
1
0 1 58 34
592
end_operator
begin_operator
goto p253 p226
1
0 1
1
0 1 58 45
468
end_operator
begin_operator
goto p253 p231
1
0 1
1
0 1 58 46
662
end_operator
begin_operator
goto p253 p255
1
0 1
1
0 1 58 59
419
end_operator
begin_operator
goto p253 p256
1
0 1
1
0 1 58 60
628
end_operator
begin_operator
goto p253 p279
1
0 1
1
0 1 58 64
296
end_operator
begin_operator
goto p253 p301
1
0 1
1
0 1 58 72
592
end_operator
begin_operator
goto p253 p303
1
0 1
1
0 1 58 73
419
end_operator
begin_operator
goto p255 p0
1
0 1
1
0 1 59 0
2340
end_operator
begin_operator
goto p255 p205
1
0 1
1
0 1 59 34
419
end_operator
begin_operator
goto p255 p231
1
0 1
1
0 1 59 46
296
end_operator
begin_operator
goto p255 p233
1
0 1
1
0 1 59 47
662
end_operator
begin_operator
goto p255 p253
1
0 1
1
0 1 59 58
419
end_operator
begin_operator
goto p255 p256
1
0 1
1
0 1 59 60
209
end_operator
begin_operator
goto p255 p279
1
0 1
1
0 1 59 64
296
end_operator
begin_operator
goto p255 p283
1
0 1
1
0 1 59 65
662
end_operator
begin_operator
goto p255 p303
1
0 1
1
0 1 59 73
592
end_operator
begin_operator
goto p256 p0
1
0 1
1
0 1 60 0
2464
end_operator
begin_operator
goto p256 p205
1
0 1
1
0 1 60 34
468
end_operator
begin_operator
goto p256 p231
1
0 1
1
0 1 60 46
209
end_operator
begin_operator
goto p256 p233
1
0 1
1
0 1 60 47
468
end_operator
begin_operator
goto p256 p253
1
0 1
1
0 1 60 58
628
end_operator
begin_operator
goto p256 p255
1
0 1
1
0 1 60 59
209
end_operator
begin_operator
goto p256 p279
1
0 1
1
0 1 60 64
468
end_operator
begin_operator
goto p256 p283
1
0 1
1
0 1 60 65
468
end_operator
begin_operator
goto p256 p284
1
0 1
1
0 1 60 66
662
end_operator
begin_operator
goto p262 p0
1
0 1
1
0 1 61 0
3305
end_operator
begin_operator
goto p262 p211
1
0 1
1
0 1 61 36
468
end_operator
begin_operator
goto p262 p213
1
0 1
1
0 1 61 37
468
end_operator
begin_operator
goto p262 p214
1
0 1
1
0 1 61 38
592
end_operator
begin_operator
goto p262 p236
1
0 1
1
0 1 61 49
296
end_operator
begin_operator
goto p262 p238
1
0 1
1
0 1 61 50
296
end_operator
begin_operator
goto p262 p288
1
0 1
1
0 1 61 67
296
end_operator
begin_operator
goto p262 p289
1
0 1
1
0 1 61 68
468
end_operator
begin_operator
goto p262 p314
1
0 1
1
0 1 61 76
592
end_operator
begin_operator
goto p267 p0
1
0 1
1
0 1 62 0
4165
end_operator
begin_operator
goto p267 p216
1
0 1
1
0 1 62 39
468
end_operator
begin_operator
goto p267 p218
1
0 1
1
0 1 62 40
468
end_operator
begin_operator
goto p267 p240
1
0 1
1
0 1 62 52
468
end_operator
begin_operator
goto p267 p243
1
0 1
1
0 1 62 53
296
end_operator
begin_operator
goto p267 p244
1
0 1
1
0 1 62 54
468
end_operator
begin_operator
goto p267 p293
1
0 1
1
0 1 62 69
296
end_operator
begin_operator
goto p267 p319
1
0 1
1
0 1 62 77
592
end_operator
begin_operator
goto p267 p342
1
0 1
1
0 1 62 87
628
end_operator
begin_operator
goto p273 p0
1
0 1
1
0 1 63 0
5263
end_operator
begin_operator
goto p273 p222
1
0 1
1
0 1 63 43
468
end_operator
begin_operator
goto p273 p223
1
0 1
1
0 1 63 44
419
end_operator
begin_operator
goto p273 p246
1
0 1
1
0 1 63 55
468
end_operator
begin_operator
goto p273 p248
1
0 1
1
0 1 63 56
209
end_operator
begin_operator
goto p273 p249
1
0 1
1
0 1 63 57
296
end_operator
begin_operator
goto p273 p297
1
0 1
1
0 1 63 70
296
end_operator
begin_operator
goto p273 p299
1
0 1
1
0 1 63 71
296
end_operator
begin_operator
goto p273 p323
1
0 1
1
0 1 63 79
419
end_operator
begin_operator
goto p279 p0
1
0 1
1
0 1 64 0
2454
end_operator
begin_operator
goto p279 p231
1
0 1
1
0 1 64 46
592
end_operator
begin_operator
goto p279 p253
1
0 1
1
0 1 64 58
296
end_operator
begin_operator
goto p279 p255
1
0 1
1
0 1 64 59
296
end_operator
begin_operator
goto p279 p256
1
0 1
1
0 1 64 60
468
end_operator
begin_operator
goto p279 p301
1
0 1
1
0 1 64 72
662
end_operator
begin_operator
goto p279 p303
1
0 1
1
0 1 64 73
296
end_operator
begin_operator
goto p279 p353
1
0 1
1
0 1 64 93
662
end_operator
begin_operator
goto p279 p354
1
0 1
1
0 1 64 94
628
end_operator
begin_operator
goto p283 p0
1
0 1
1
0 1 65 0
2885
end_operator
begin_operator
goto p283 p231
1
0 1
1
0 1 65 46
592
end_operator
begin_operator
goto p283 p233
1
0 1
1
0 1 65 47
419
end_operator
begin_operator
goto p283 p234
1
0 1
1
0 1 65 48
468
end_operator
begin_operator
goto p283 p256
1
0 1
1
0 1 65 60
468
end_operator
begin_operator
goto p283 p284
1
0 1
1
0 1 65 66
209
end_operator
begin_operator
goto p283 p309
1
0 1
1
0 1 65 74
296
end_operator
begin_operator
goto p283 p333
1
0 1
1
0 1 65 81
419
end_operator
begin_operator
goto p283 p358
1
0 1
1
0 1 65 96
628
end_operator
begin_operator
goto p284 p0
1
0 1
1
0 1 66 0
3009
end_operator
begin_operator
goto p284 p233
1
0 1
1
0 1 66 47
468
end_operator
begin_operator
goto p284 p234
1
0 1
1
0 1 66 48
419
end_operator
begin_operator
goto p284 p236
1
0 1
1
0 1 66 49
592
end_operator
begin_operator
goto p284 p283
1
0 1
1
0 1 66 65
209
end_operator
begin_operator
goto p284 p309
1
0 1
1
0 1 66 74
209
end_operator
begin_operator
goto p284 p333
1
0 1
1
0 1 66 81
468
end_operator
begin_operator
goto p284 p336
1
0 1
1
0 1 66 82
592
end_operator
begin_operator
goto p284 p358
1
0 1
1
0 1 66 96
662
end_operator
begin_operator
goto p288 p0
1
0 1
1
0 1 67 0
3601
end_operator
begin_operator
goto p288 p236
1
0 1
1
0 1 67 49
592
end_operator
begin_operator
goto p288 p238
1
0 1
1
0 1 67 50
419
end_operator
begin_operator
goto p288 p262
1
0 1
1
0 1 67 61
296
end_operator
begin_operator
goto p288 p289
1
0 1
1
0 1 67 68
209
end_operator
begin_operator
goto p288 p314
1
0 1
1
0 1 67 76
296
end_operator
begin_operator
goto p288 p336
1
0 1
1
0 1 67 82
592
end_operator
begin_operator
goto p288 p338
1
0 1
1
0 1 67 83
419
end_operator
begin_operator
goto p288 p339
1
0 1
1
0 1 67 84
468
end_operator
begin_operator
goto p289 p0
1
0 1
1
0 1 68 0
3773
end_operator
begin_operator
goto p289 p238
1
0 1
1
0 1 68 50
468
end_operator
begin_operator
goto p289 p240
1
0 1
1
0 1 68 52
468
end_operator
begin_operator
goto p289 p262
1
0 1
1
0 1 68 61
468
end_operator
begin_operator
goto p289 p288
1
0 1
1
0 1 68 67
209
end_operator
begin_operator
goto p289 p314
1
0 1
1
0 1 68 76
209
end_operator
begin_operator
goto p289 p338
1
0 1
1
0 1 68 83
468
end_operator
begin_operator
goto p289 p339
1
0 1
1
0 1 68 84
419
end_operator
begin_operator
goto p289 p341
1
0 1
1
0 1 68 86
592
end_operator
begin_operator
goto p293 p0
1
0 1
1
0 1 69 0
4461
end_operator
begin_operator
goto p293 p243
1
0 1
1
0 1 69 53
419
end_operator
begin_operator
goto p293 p244
1
0 1
1
0 1 69 54
468
end_operator
begin_operator
goto p293 p267
1
0 1
1
0 1 69 62
296
end_operator
begin_operator
goto p293 p319
1
0 1
1
0 1 69 77
296
end_operator
begin_operator
goto p293 p320
1
0 1
1
0 1 69 78
468
end_operator
begin_operator
goto p293 p341
1
0 1
1
0 1 69 86
592
end_operator
begin_operator
goto p293 p342
1
0 1
1
0 1 69 87
468
end_operator
begin_operator
goto p293 p344
1
0 1
1
0 1 69 88
468
end_operator
begin_operator
goto p297 p0
1
0 1
1
0 1 70 0
5149
end_operator
begin_operator
goto p297 p246
1
0 1
1
0 1 70 55
468
end_operator
begin_operator
goto p297 p248
1
0 1
1
0 1 70 56
468
end_operator
begin_operator
goto p297 p273
1
0 1
1
0 1 70 63
296
end_operator
begin_operator
goto p297 p299
1
0 1
1
0 1 70 71
419
end_operator
begin_operator
goto p297 p320
1
0 1
1
0 1 70 78
468
end_operator
begin_operator
goto p297 p323
1
0 1
1
0 1 70 79
296
end_operator
begin_operator
goto p297 p346
1
0 1
1
0 1 70 89
468
end_operator
begin_operator
goto p297 p347
1
0 1
1
0 1 70 90
419
end_operator
begin_operator
goto p299 p0
1
0 1
1
0 1 71 0
5537
end_operator
begin_operator
goto p299 p223
1
0 1
1
0 1 71 44
662
end_operator
begin_operator
goto p299 p248
1
0 1
1
0 1 71 56
468
end_operator
begin_operator
goto p299 p249
1
0 1
1
0 1 71 57
419
end_operator
begin_operator
goto p299 p273
1
0 1
1
0 1 71 63
296
end_operator
begin_operator
goto p299 p297
1
0 1
1
0 1 71 70
419
end_operator
begin_operator
goto p299 p323
1
0 1
1
0 1 71 79
296
end_operator
begin_operator
goto p299 p347
1
0 1
1
0 1 71 90
592
end_operator
begin_operator
goto p299 p349
1
0 1
1
0 1 71 91
419
end_operator
begin_operator
goto p301 p0
1
0 1
1
0 1 72 0
2546
end_operator
begin_operator
goto p301 p226
1
0 1
1
0 1 72 45
628
end_operator
begin_operator
goto p301 p253
1
0 1
1
0 1 72 58
592
end_operator
begin_operator
goto p301 p279
1
0 1
1
0 1 72 64
662
end_operator
begin_operator
goto p301 p303
1
0 1
1
0 1 72 73
419
end_operator
begin_operator
goto p301 p325
1
0 1
1
0 1 72 80
296
end_operator
begin_operator
goto p301 p351
1
0 1
1
0 1 72 92
419
end_operator
begin_operator
goto p301 p353
1
0 1
1
0 1 72 93
592
end_operator
begin_operator
goto p301 p377
1
0 1
1
0 1 72 104
662
end_operator
begin_operator
goto p303 p0
1
0 1
1
0 1 73 0
2614
end_operator
begin_operator
goto p303 p253
1
0 1
1
0 1 73 58
419
end_operator
begin_operator
goto p303 p255
1
0 1
1
0 1 73 59
592
end_operator
begin_operator
goto p303 p279
1
0 1
1
0 1 73 64
296
end_operator
begin_operator
goto p303 p301
1
0 1
1
0 1 73 72
419
end_operator
begin_operator
goto p303 p325
1
0 1
1
0 1 73 80
662
end_operator
begin_operator
goto p303 p351
1
0 1
1
0 1 73 92
592
end_operator
begin_operator
goto p303 p353
1
0 1
1
0 1 73 93
419
end_operator
begin_operator
goto p303 p354
1
0 1
1
0 1 73 94
468
end_operator
begin_operator
goto p309 p0
1
0 1
1
0 1 74 0
3181
end_operator
begin_operator
goto p309 p234
1
0 1
1
0 1 74 48
628
end_operator
begin_operator
goto p309 p283
1
0 1
1
0 1 74 65
296
end_operator
begin_operator
goto p309 p284
1
0 1
1
0 1 74 66
209
end_operator
begin_operator
goto p309 p333
1
0 1
1
0 1 74 81
296
end_operator
begin_operator
goto p309 p336
1
0 1
1
0 1 74 82
468
end_operator
begin_operator
goto p309 p357
1
0 1
1
0 1 74 95
592
end_operator
begin_operator
goto p309 p358
1
0 1
1
0 1 74 96
468
end_operator
begin_operator
goto p309 p360
1
0 1
1
0 1 74 97
468
end_operator
begin_operator
goto p31 p0
1
0 1
1
0 1 75 0
1290
end_operator
begin_operator
goto p31 p105
1
0 1
1
0 1 75 2
662
end_operator
begin_operator
goto p31 p106
1
0 1
1
0 1 75 3
628
end_operator
begin_operator
goto p31 p108
1
0 1
1
0 1 75 4
764
end_operator
begin_operator
goto p31 p34
1
0 1
1
0 1 75 85
628
end_operator
begin_operator
goto p31 p5
1
0 1
1
0 1 75 132
296
end_operator
begin_operator
goto p31 p7
1
0 1
1
0 1 75 139
296
end_operator
begin_operator
goto p31 p8
1
0 1
1
0 1 75 143
468
end_operator
begin_operator
goto p31 p81
1
0 1
1
0 1 75 144
419
end_operator
begin_operator
goto p314 p0
1
0 1
1
0 1 76 0
3897
end_operator
begin_operator
goto p314 p262
1
0 1
1
0 1 76 61
592
end_operator
begin_operator
goto p314 p288
1
0 1
1
0 1 76 67
296
end_operator
begin_operator
goto p314 p289
1
0 1
1
0 1 76 68
209
end_operator
begin_operator
goto p314 p338
1
0 1
1
0 1 76 83
296
end_operator
begin_operator
goto p314 p339
1
0 1
1
0 1 76 84
209
end_operator
begin_operator
goto p314 p341
1
0 1
1
0 1 76 86
468
end_operator
begin_operator
goto p314 p365
1
0 1
1
0 1 76 98
468
end_operator
begin_operator
goto p314 p389
1
0 1
1
0 1 76 109
628
end_operator
begin_operator
goto p319 p0
1
0 1
1
0 1 77 0
4757
end_operator
begin_operator
goto p319 p267
1
0 1
1
0 1 77 62
592
end_operator
begin_operator
goto p319 p293
1
0 1
1
0 1 77 69
296
end_operator
begin_operator
goto p319 p320
1
0 1
1
0 1 77 78
209
end_operator
begin_operator
goto p319 p342
1
0 1
1
0 1 77 87
468
end_operator
begin_operator
goto p319 p344
1
0 1
1
0 1 77 88
209
end_operator
begin_operator
goto p319 p346
1
0 1
1
0 1 77 89
468
end_operator
begin_operator
goto p319 p368
1
0 1
1
0 1 77 99
468
end_operator
begin_operator
goto p319 p370
1
0 1
1
0 1 77 101
468
end_operator
begin_operator
goto p320 p0
1
0 1
1
0 1 78 0
4929
end_operator
begin_operator
goto p320 p293
1
0 1
1
0 1 78 69
468
end_operator
begin_operator
goto p320 p297
1
0 1
1
0 1 78 70
468
end_operator
begin_operator
goto p320 p319
1
0 1
1
0 1 78 77
209
end_operator
begin_operator
goto p320 p344
1
0 1
1
0 1 78 88
296
end_operator
begin_operator
goto p320 p346
1
0 1
1
0 1 78 89
296
end_operator
begin_operator
goto p320 p347
1
0 1
1
0 1 78 90
468
end_operator
begin_operator
goto p320 p368
1
0 1
1
0 1 78 99
592
end_operator
begin_operator
goto p320 p370
1
0 1
1
0 1 78 101
419
end_operator
begin_operator
goto p323 p0
1
0 1
1
0 1 79 0
5445
end_operator
begin_operator
goto p323 p273
1
0 1
1
0 1 79 63
419
end_operator
begin_operator
goto p323 p297
1
0 1
1
0 1 79 70
296
end_operator
begin_operator
goto p323 p299
1
0 1
1
0 1 79 71
296
end_operator
begin_operator
goto p323 p320
1
0 1
1
0 1 79 78
628
end_operator
begin_operator
goto p323 p346
1
0 1
1
0 1 79 89
468
end_operator
begin_operator
goto p323 p347
1
0 1
1
0 1 79 90
296
end_operator
begin_operator
goto p323 p349
1
0 1
1
0 1 79 91
296
end_operator
begin_operator
goto p323 p373
1
0 1
1
0 1 79 102
419
end_operator
begin_operator
goto p325 p0
1
0 1
1
0 1 80 0
2721
end_operator
begin_operator
goto p325 p301
1
0 1
1
0 1 80 72
296
end_operator
begin_operator
goto p325 p303
1
0 1
1
0 1 80 73
662
end_operator
begin_operator
goto p325 p351
1
0 1
1
0 1 80 92
296
end_operator
begin_operator
goto p325 p353
1
0 1
1
0 1 80 93
662
end_operator
begin_operator
goto p325 p375
1
0 1
1
0 1 80 103
419
end_operator
begin_operator
goto p325 p377
1
0 1
1
0 1 80 104
592
end_operator
begin_operator
goto p325 p400
1
0 1
1
0 1 80 115
628
end_operator
begin_operator
goto p325 p401
1
0 1
1
0 1 80 116
662
end_operator
begin_operator
goto p333 p0
1
0 1
1
0 1 81 0
3229
end_operator
begin_operator
goto p333 p283
1
0 1
1
0 1 81 65
419
end_operator
begin_operator
goto p333 p284
1
0 1
1
0 1 81 66
468
end_operator
begin_operator
goto p333 p309
1
0 1
1
0 1 81 74
296
end_operator
begin_operator
goto p333 p357
1
0 1
1
0 1 81 95
296
end_operator
begin_operator
goto p333 p358
1
0 1
1
0 1 81 96
209
end_operator
begin_operator
goto p333 p360
1
0 1
1
0 1 81 97
468
end_operator
begin_operator
goto p333 p381
1
0 1
1
0 1 81 106
592
end_operator
begin_operator
goto p333 p408
1
0 1
1
0 1 81 120
628
end_operator
begin_operator
goto p336 p0
1
0 1
1
0 1 82 0
3601
end_operator
begin_operator
goto p336 p284
1
0 1
1
0 1 82 66
592
end_operator
begin_operator
goto p336 p288
1
0 1
1
0 1 82 67
592
end_operator
begin_operator
goto p336 p309
1
0 1
1
0 1 82 74
468
end_operator
begin_operator
goto p336 p338
1
0 1
1
0 1 82 83
419
end_operator
begin_operator
goto p336 p339
1
0 1
1
0 1 82 84
628
end_operator
begin_operator
goto p336 p360
1
0 1
1
0 1 82 97
296
end_operator
begin_operator
goto p336 p386
1
0 1
1
0 1 82 107
419
end_operator
begin_operator
goto p336 p388
1
0 1
1
0 1 82 108
592
end_operator
begin_operator
goto p338 p0
1
0 1
1
0 1 83 0
3849
end_operator
begin_operator
goto p338 p288
1
0 1
1
0 1 83 67
419
end_operator
begin_operator
goto p338 p289
1
0 1
1
0 1 83 68
468
end_operator
begin_operator
goto p338 p314
1
0 1
1
0 1 83 76
296
end_operator
begin_operator
goto p338 p336
1
0 1
1
0 1 83 82
419
end_operator
begin_operator
goto p338 p339
1
0 1
1
0 1 83 84
209
end_operator
begin_operator
goto p338 p365
1
0 1
1
0 1 83 98
468
end_operator
begin_operator
goto p338 p388
1
0 1
1
0 1 83 108
419
end_operator
begin_operator
goto p338 p389
1
0 1
1
0 1 83 109
468
end_operator
begin_operator
goto p339 p0
1
0 1
1
0 1 84 0
4021
end_operator
begin_operator
goto p339 p288
1
0 1
1
0 1 84 67
468
end_operator
begin_operator
goto p339 p289
1
0 1
1
0 1 84 68
419
end_operator
begin_operator
goto p339 p314
1
0 1
1
0 1 84 76
209
end_operator
begin_operator
goto p339 p338
1
0 1
1
0 1 84 83
209
end_operator
begin_operator
goto p339 p341
1
0 1
1
0 1 84 86
419
end_operator
begin_operator
goto p339 p365
1
0 1
1
0 1 84 98
296
end_operator
begin_operator
goto p339 p388
1
0 1
1
0 1 84 108
468
end_operator
begin_operator
goto p339 p389
1
0 1
1
0 1 84 109
419
end_operator
begin_operator
goto p34 p0
1
0 1
1
0 1 85 0
1918
end_operator
begin_operator
goto p34 p10
1
0 1
1
0 1 85 1
296
end_operator
begin_operator
goto p34 p11
1
0 1
1
0 1 85 5
468
end_operator
begin_operator
goto p34 p31
1
0 1
1
0 1 85 75
628
end_operator
begin_operator
goto p34 p61
1
0 1
1
0 1 85 133
468
end_operator
begin_operator
goto p34 p7
1
0 1
1
0 1 85 139
468
end_operator
begin_operator
goto p34 p8
1
0 1
1
0 1 85 143
296
end_operator
begin_operator
goto p34 p84
1
0 1
1
0 1 85 145
419
end_operator
begin_operator
goto p34 p85
1
0 1
1
0 1 85 146
468
end_operator
begin_operator
goto p341 p0
1
0 1
1
0 1 86 0
4365
end_operator
begin_operator
goto p341 p293
1
0 1
1
0 1 86 69
592
end_operator
begin_operator
goto p341 p314
1
0 1
1
0 1 86 76
468
end_operator
begin_operator
goto p341 p339
1
0 1
1
0 1 86 84
419
end_operator
begin_operator
goto p341 p342
1
0 1
1
0 1 86 87
209
end_operator
begin_operator
goto p341 p365
1
0 1
1
0 1 86 98
296
end_operator
begin_operator
goto p341 p368
1
0 1
1
0 1 86 99
468
end_operator
begin_operator
goto p341 p389
1
0 1
1
0 1 86 109
592
end_operator
begin_operator
goto p341 p392
1
0 1
1
0 1 86 110
468
end_operator
begin_operator
goto p342 p0
1
0 1
1
0 1 87 0
4537
end_operator
begin_operator
goto p342 p293
1
0 1
1
0 1 87 69
468
end_operator
begin_operator
goto p342 p319
1
0 1
1
0 1 87 77
468
end_operator
begin_operator
goto p342 p341
1
0 1
1
0 1 87 86
209
end_operator
begin_operator
goto p342 p344
1
0 1
1
0 1 87 88
419
end_operator
begin_operator
goto p342 p365
1
0 1
1
0 1 87 98
468
end_operator
begin_operator
goto p342 p368
1
0 1
1
0 1 87 99
296
end_operator
begin_operator
goto p342 p392
1
0 1
1
0 1 87 110
419
end_operator
begin_operator
goto p342 p394
1
0 1
1
0 1 87 111
592
end_operator
begin_operator
goto p344 p0
1
0 1
1
0 1 88 0
4881
end_operator
begin_operator
goto p344 p293
1
0 1
1
0 1 88 69
468
end_operator
begin_operator
goto p344 p319
1
0 1
1
0 1 88 77
209
end_operator
begin_operator
goto p344 p320
1
0 1
1
0 1 88 78
296
end_operator
begin_operator
goto p344 p342
1
0 1
1
0 1 88 87
419
end_operator
begin_operator
goto p344 p346
1
0 1
1
0 1 88 89
419
end_operator
begin_operator
goto p344 p368
1
0 1
1
0 1 88 99
296
end_operator
begin_operator
goto p344 p370
1
0 1
1
0 1 88 101
296
end_operator
begin_operator
goto p344 p394
1
0 1
1
0 1 88 111
419
end_operator
begin_operator
goto p346 p0
1
0 1
1
0 1 89 0
5225
end_operator
begin_operator
goto p346 p297
1
0 1
1
0 1 89 70
468
end_operator
begin_operator
goto p346 p320
1
0 1
1
0 1 89 78
296
end_operator
begin_operator
goto p346 p344
1
0 1
1
0 1 89 88
419
end_operator
begin_operator
goto p346 p347
1
0 1
1
0 1 89 90
209
end_operator
begin_operator
goto p346 p370
1
0 1
1
0 1 89 101
296
end_operator
begin_operator
goto p346 p373
1
0 1
1
0 1 89 102
468
end_operator
begin_operator
goto p346 p396
1
0 1
1
0 1 89 112
419
end_operator
begin_operator
goto p346 p397
1
0 1
1
0 1 89 113
468
end_operator
begin_operator
goto p347 p0
1
0 1
1
0 1 90 0
5397
end_operator
begin_operator
goto p347 p297
1
0 1
1
0 1 90 70
419
end_operator
begin_operator
goto p347 p320
1
0 1
1
0 1 90 78
468
end_operator
begin_operator
goto p347 p323
1
0 1
1
0 1 90 79
296
end_operator
begin_operator
goto p347 p346
1
0 1
1
0 1 90 89
209
end_operator
begin_operator
goto p347 p349
1
0 1
1
0 1 90 91
419
end_operator
begin_operator
goto p347 p373
1
0 1
1
0 1 90 102
296
end_operator
begin_operator
goto p347 p396
1
0 1
1
0 1 90 112
468
end_operator
begin_operator
goto p347 p397
1
0 1
1
0 1 90 113
419
end_operator
begin_operator
goto p349 p0
1
0 1
1
0 1 91 0
5741
end_operator
begin_operator
goto p349 p297
1
0 1
1
0 1 91 70
592
end_operator
begin_operator
goto p349 p299
1
0 1
1
0 1 91 71
419
end_operator
begin_operator
goto p349 p323
1
0 1
1
0 1 91 79
296
end_operator
begin_operator
goto p349 p347
1
0 1
1
0 1 91 90
419
end_operator
begin_operator
goto p349 p373
1
0 1
1
0 1 91 102
296
end_operator
begin_operator
goto p349 p397
1
0 1
1
0 1 91 113
592
end_operator
begin_operator
goto p349 p399
1
0 1
1
0 1 91 114
419
end_operator
begin_operator
goto p349 p424
1
0 1
1
0 1 91 129
628
end_operator
begin_operator
goto p351 p0
1
0 1
1
0 1 92 0
2965
end_operator
begin_operator
goto p351 p301
1
0 1
1
0 1 92 72
419
end_operator
begin_operator
goto p351 p303
1
0 1
1
0 1 92 73
592
end_operator
begin_operator
goto p351 p325
1
0 1
1
0 1 92 80
296
end_operator
begin_operator
goto p351 p353
1
0 1
1
0 1 92 93
419
end_operator
begin_operator
goto p351 p375
1
0 1
1
0 1 92 103
296
end_operator
begin_operator
goto p351 p377
1
0 1
1
0 1 92 104
296
end_operator
begin_operator
goto p351 p400
1
0 1
1
0 1 92 115
468
end_operator
begin_operator
goto p351 p401
1
0 1
1
0 1 92 116
419
end_operator
begin_operator
goto p353 p0
1
0 1
1
0 1 93 0
3033
end_operator
begin_operator
goto p353 p301
1
0 1
1
0 1 93 72
592
end_operator
begin_operator
goto p353 p303
1
0 1
1
0 1 93 73
419
end_operator
begin_operator
goto p353 p351
1
0 1
1
0 1 93 92
419
end_operator
begin_operator
goto p353 p354
1
0 1
1
0 1 93 94
209
end_operator
begin_operator
goto p353 p377
1
0 1
1
0 1 93 104
296
end_operator
begin_operator
goto p353 p380
1
0 1
1
0 1 93 105
468
end_operator
begin_operator
goto p353 p403
1
0 1
1
0 1 93 117
419
end_operator
begin_operator
goto p353 p405
1
0 1
1
0 1 93 118
592
end_operator
begin_operator
goto p354 p0
1
0 1
1
0 1 94 0
3067
end_operator
begin_operator
goto p354 p279
1
0 1
1
0 1 94 64
628
end_operator
begin_operator
goto p354 p303
1
0 1
1
0 1 94 73
468
end_operator
begin_operator
goto p354 p353
1
0 1
1
0 1 94 93
209
end_operator
begin_operator
goto p354 p377
1
0 1
1
0 1 94 104
468
end_operator
begin_operator
goto p354 p380
1
0 1
1
0 1 94 105
296
end_operator
begin_operator
goto p354 p381
1
0 1
1
0 1 94 106
468
end_operator
begin_operator
goto p354 p403
1
0 1
1
0 1 94 117
468
end_operator
begin_operator
goto p354 p405
1
0 1
1
0 1 94 118
468
end_operator
begin_operator
goto p357 p0
1
0 1
1
0 1 95 0
3277
end_operator
begin_operator
goto p357 p309
1
0 1
1
0 1 95 74
592
end_operator
begin_operator
goto p357 p333
1
0 1
1
0 1 95 81
296
end_operator
begin_operator
goto p357 p358
1
0 1
1
0 1 95 96
209
end_operator
begin_operator
goto p357 p380
1
0 1
1
0 1 95 105
468
end_operator
begin_operator
goto p357 p381
1
0 1
1
0 1 95 106
296
end_operator
begin_operator
goto p357 p405
1
0 1
1
0 1 95 118
592
end_operator
begin_operator
goto p357 p407
1
0 1
1
0 1 95 119
419
end_operator
begin_operator
goto p357 p408
1
0 1
1
0 1 95 120
468
end_operator
begin_operator
goto p358 p0
1
0 1
1
0 1 96 0
3401
end_operator
begin_operator
goto p358 p309
1
0 1
1
0 1 96 74
468
end_operator
begin_operator
goto p358 p333
1
0 1
1
0 1 96 81
209
end_operator
begin_operator
goto p358 p357
1
0 1
1
0 1 96 95
209
end_operator
begin_operator
goto p358 p360
1
0 1
1
0 1 96 97
419
end_operator
begin_operator
goto p358 p381
1
0 1
1
0 1 96 106
468
end_operator
begin_operator
goto p358 p407
1
0 1
1
0 1 96 119
468
end_operator
begin_operator
goto p358 p408
1
0 1
1
0 1 96 120
419
end_operator
begin_operator
goto p358 p410
1
0 1
1
0 1 96 121
592
end_operator
begin_operator
goto p360 p0
1
0 1
1
0 1 97 0
3649
end_operator
begin_operator
goto p360 p309
1
0 1
1
0 1 97 74
468
end_operator
begin_operator
goto p360 p333
1
0 1
1
0 1 97 81
468
end_operator
begin_operator
goto p360 p336
1
0 1
1
0 1 97 82
296
end_operator
begin_operator
goto p360 p358
1
0 1
1
0 1 97 96
419
end_operator
begin_operator
goto p360 p386
1
0 1
1
0 1 97 107
296
end_operator
begin_operator
goto p360 p408
1
0 1
1
0 1 97 120
592
end_operator
begin_operator
goto p360 p410
1
0 1
1
0 1 97 121
419
end_operator
begin_operator
goto p360 p412
1
0 1
1
0 1 97 122
592
end_operator
begin_operator
goto p365 p0
1
0 1
1
0 1 98 0
4317
end_operator
begin_operator
goto p365 p338
1
0 1
1
0 1 98 83
468
end_operator
begin_operator
goto p365 p339
1
0 1
1
0 1 98 84
296
end_operator
begin_operator
goto p365 p341
1
0 1
1
0 1 98 86
296
end_operator
begin_operator
goto p365 p388
1
0 1
1
0 1 98 108
468
end_operator
begin_operator
goto p365 p389
1
0 1
1
0 1 98 109
296
end_operator
begin_operator
goto p365 p392
1
0 1
1
0 1 98 110
468
end_operator
begin_operator
goto p365 p414
1
0 1
1
0 1 98 123
468
end_operator
begin_operator
goto p365 p415
1
0 1
1
0 1 98 124
419
end_operator
begin_operator
goto p368 p0
1
0 1
1
0 1 99 0
4833
end_operator
begin_operator
goto p368 p319
1
0 1
1
0 1 99 77
468
end_operator
begin_operator
goto p368 p341
1
0 1
1
0 1 99 86
468
end_operator
begin_operator
goto p368 p342
1
0 1
1
0 1 99 87
296
end_operator
begin_operator
goto p368 p344
1
0 1
1
0 1 99 88
296
end_operator
begin_operator
goto p368 p370
1
0 1
1
0 1 99 101
419
end_operator
begin_operator
goto p368 p392
1
0 1
1
0 1 99 110
296
end_operator
begin_operator
goto p368 p394
1
0 1
1
0 1 99 111
296
end_operator
begin_operator
goto p368 p418
1
0 1
1
0 1 99 126
419
end_operator
begin_operator
goto p37 p0
1
0 1
1
0 1 100 0
2546
end_operator
begin_operator
goto p37 p10
1
0 1
1
0 1 100 1
468
end_operator
begin_operator
goto p37 p11
1
0 1
1
0 1 100 5
296
end_operator
begin_operator
goto p37 p13
1
0 1
1
0 1 100 11
296
end_operator
begin_operator
goto p37 p34
1
0 1
1
0 1 100 85
628
end_operator
begin_operator
goto p37 p61
1
0 1
1
0 1 100 133
296
end_operator
begin_operator
goto p37 p64
1
0 1
1
0 1 100 134
468
end_operator
begin_operator
goto p37 p85
1
0 1
1
0 1 100 146
592
end_operator
begin_operator
goto p37 p88
1
0 1
1
0 1 100 147
468
end_operator
begin_operator
goto p370 p0
1
0 1
1
0 1 101 0
5177
end_operator
begin_operator
goto p370 p320
1
0 1
1
0 1 101 78
419
end_operator
begin_operator
goto p370 p344
1
0 1
1
0 1 101 88
296
end_operator
begin_operator
goto p370 p346
1
0 1
1
0 1 101 89
296
end_operator
begin_operator
goto p370 p368
1
0 1
1
0 1 101 99
419
end_operator
begin_operator
goto p370 p394
1
0 1
1
0 1 101 111
296
end_operator
begin_operator
goto p370 p396
1
0 1
1
0 1 101 112
296
end_operator
begin_operator
goto p370 p397
1
0 1
1
0 1 101 113
468
end_operator
begin_operator
goto p370 p420
1
0 1
1
0 1 101 127
419
end_operator
begin_operator
goto p373 p0
1
0 1
1
0 1 102 0
5693
end_operator
begin_operator
goto p373 p323
1
0 1
1
0 1 102 79
419
end_operator
begin_operator
goto p373 p347
1
0 1
1
0 1 102 90
296
end_operator
begin_operator
goto p373 p349
1
0 1
1
0 1 102 91
296
end_operator
begin_operator
goto p373 p396
1
0 1
1
0 1 102 112
468
end_operator
begin_operator
goto p373 p397
1
0 1
1
0 1 102 113
296
end_operator
begin_operator
goto p373 p399
1
0 1
1
0 1 102 114
296
end_operator
begin_operator
goto p373 p423
1
0 1
1
0 1 102 128
419
end_operator
begin_operator
goto p373 p424
1
0 1
1
0 1 102 129
468
end_operator
begin_operator
goto p375 p0
1
0 1
1
0 1 103 0
3140
end_operator
begin_operator
goto p375 p301
1
0 1
1
0 1 103 72
662
end_operator
begin_operator
goto p375 p325
1
0 1
1
0 1 103 80
419
end_operator
begin_operator
goto p375 p351
1
0 1
1
0 1 103 92
296
end_operator
begin_operator
goto p375 p353
1
0 1
1
0 1 103 93
662
end_operator
begin_operator
goto p375 p377
1
0 1
1
0 1 103 104
419
end_operator
begin_operator
goto p375 p400
1
0 1
1
0 1 103 115
209
end_operator
begin_operator
goto p375 p401
1
0 1
1
0 1 103 116
296
end_operator
begin_operator
goto p375 p403
1
0 1
1
0 1 103 117
662
end_operator
begin_operator
goto p377 p0
1
0 1
1
0 1 104 0
3208
end_operator
begin_operator
goto p377 p325
1
0 1
1
0 1 104 80
592
end_operator
begin_operator
goto p377 p351
1
0 1
1
0 1 104 92
296
end_operator
begin_operator
goto p377 p353
1
0 1
1
0 1 104 93
296
end_operator
begin_operator
goto p377 p354
1
0 1
1
0 1 104 94
468
end_operator
begin_operator
goto p377 p375
1
0 1
1
0 1 104 103
419
end_operator
begin_operator
goto p377 p400
1
0 1
1
0 1 104 115
468
end_operator
begin_operator
goto p377 p401
1
0 1
1
0 1 104 116
296
end_operator
begin_operator
goto p377 p403
1
0 1
1
0 1 104 117
296
end_operator
begin_operator
goto p380 p0
1
0 1
1
0 1 105 0
3310
end_operator
begin_operator
goto p380 p353
1
0 1
1
0 1 105 93
468
end_operator
begin_operator
goto p380 p354
1
0 1
1
0 1 105 94
296
end_operator
begin_operator
goto p380 p357
1
0 1
1
0 1 105 95
468
end_operator
begin_operator
goto p380 p377
1
0 1
1
0 1 105 104
628
end_operator
begin_operator
goto p380 p381
1
0 1
1
0 1 105 106
209
end_operator
begin_operator
goto p380 p403
1
0 1
1
0 1 105 117
468
end_operator
begin_operator
goto p380 p405
1
0 1
1
0 1 105 118
209
end_operator
begin_operator
goto p380 p407
1
0 1
1
0 1 105 119
468
end_operator
begin_operator
goto p381 p0
1
0 1
1
0 1 106 0
3390
end_operator
begin_operator
goto p381 p333
1
0 1
1
0 1 106 81
592
end_operator
begin_operator
goto p381 p354
1
0 1
1
0 1 106 94
468
end_operator
begin_operator
goto p381 p357
1
0 1
1
0 1 106 95
296
end_operator
begin_operator
goto p381 p358
1
0 1
1
0 1 106 96
468
end_operator
begin_operator
goto p381 p380
1
0 1
1
0 1 106 105
209
end_operator
begin_operator
goto p381 p405
1
0 1
1
0 1 106 118
296
end_operator
begin_operator
goto p381 p407
1
0 1
1
0 1 106 119
296
end_operator
begin_operator
goto p381 p408
1
0 1
1
0 1 106 120
468
end_operator
begin_operator
goto p386 p0
1
0 1
1
0 1 107 0
3945
end_operator
begin_operator
goto p386 p336
1
0 1
1
0 1 107 82
419
end_operator
begin_operator
goto p386 p338
1
0 1
1
0 1 107 83
592
end_operator
begin_operator
goto p386 p358
1
0 1
1
0 1 107 96
662
end_operator
begin_operator
goto p386 p360
1
0 1
1
0 1 107 97
296
end_operator
begin_operator
goto p386 p388
1
0 1
1
0 1 107 108
419
end_operator
begin_operator
goto p386 p389
1
0 1
1
0 1 107 109
628
end_operator
begin_operator
goto p386 p410
1
0 1
1
0 1 107 121
296
end_operator
begin_operator
goto p386 p412
1
0 1
1
0 1 107 122
296
end_operator
begin_operator
goto p388 p0
1
0 1
1
0 1 108 0
4193
end_operator
begin_operator
goto p388 p338
1
0 1
1
0 1 108 83
419
end_operator
begin_operator
goto p388 p339
1
0 1
1
0 1 108 84
468
end_operator
begin_operator
goto p388 p365
1
0 1
1
0 1 108 98
468
end_operator
begin_operator
goto p388 p386
1
0 1
1
0 1 108 107
419
end_operator
begin_operator
goto p388 p389
1
0 1
1
0 1 108 109
209
end_operator
begin_operator
goto p388 p412
1
0 1
1
0 1 108 122
296
end_operator
begin_operator
goto p388 p414
1
0 1
1
0 1 108 123
296
end_operator
begin_operator
goto p388 p415
1
0 1
1
0 1 108 124
468
end_operator
begin_operator
goto p389 p0
1
0 1
1
0 1 109 0
4317
end_operator
begin_operator
goto p389 p338
1
0 1
1
0 1 109 83
468
end_operator
begin_operator
goto p389 p339
1
0 1
1
0 1 109 84
419
end_operator
begin_operator
goto p389 p365
1
0 1
1
0 1 109 98
296
end_operator
begin_operator
goto p389 p388
1
0 1
1
0 1 109 108
209
end_operator
begin_operator
goto p389 p412
1
0 1
1
0 1 109 122
468
end_operator
begin_operator
goto p389 p414
1
0 1
1
0 1 109 123
209
end_operator
begin_operator
goto p389 p415
1
0 1
1
0 1 109 124
296
end_operator
begin_operator
goto p389 p416
1
0 1
1
0 1 109 125
468
end_operator
begin_operator
goto p392 p0
1
0 1
1
0 1 110 0
4785
end_operator
begin_operator
goto p392 p341
1
0 1
1
0 1 110 86
468
end_operator
begin_operator
goto p392 p342
1
0 1
1
0 1 110 87
419
end_operator
begin_operator
goto p392 p365
1
0 1
1
0 1 110 98
468
end_operator
begin_operator
goto p392 p368
1
0 1
1
0 1 110 99
296
end_operator
begin_operator
goto p392 p394
1
0 1
1
0 1 110 111
419
end_operator
begin_operator
goto p392 p415
1
0 1
1
0 1 110 124
468
end_operator
begin_operator
goto p392 p416
1
0 1
1
0 1 110 125
296
end_operator
begin_operator
goto p392 p418
1
0 1
1
0 1 110 126
296
end_operator
begin_operator
goto p394 p0
1
0 1
1
0 1 111 0
5129
end_operator
begin_operator
goto p394 p344
1
0 1
1
0 1 111 88
419
end_operator
begin_operator
goto p394 p346
1
0 1
1
0 1 111 89
592
end_operator
begin_operator
goto p394 p368
1
0 1
1
0 1 111 99
296
end_operator
begin_operator
goto p394 p370
1
0 1
1
0 1 111 101
296
end_operator
begin_operator
goto p394 p392
1
0 1
1
0 1 111 110
419
end_operator
begin_operator
goto p394 p396
1
0 1
1
0 1 111 112
419
end_operator
begin_operator
goto p394 p418
1
0 1
1
0 1 111 126
296
end_operator
begin_operator
goto p394 p420
1
0 1
1
0 1 111 127
296
end_operator
begin_operator
goto p396 p0
1
0 1
1
0 1 112 0
5473
end_operator
begin_operator
goto p396 p346
1
0 1
1
0 1 112 89
419
end_operator
begin_operator
goto p396 p347
1
0 1
1
0 1 112 90
468
end_operator
begin_operator
goto p396 p370
1
0 1
1
0 1 112 101
296
end_operator
begin_operator
goto p396 p373
1
0 1
1
0 1 112 102
468
end_operator
begin_operator
goto p396 p394
1
0 1
1
0 1 112 111
419
end_operator
begin_operator
goto p396 p397
1
0 1
1
0 1 112 113
209
end_operator
begin_operator
goto p396 p420
1
0 1
1
0 1 112 127
296
end_operator
begin_operator
goto p396 p423
1
0 1
1
0 1 112 128
468
end_operator
begin_operator
goto p397 p0
1
0 1
1
0 1 113 0
5645
end_operator
begin_operator
goto p397 p347
1
0 1
1
0 1 113 90
419
end_operator
begin_operator
goto p397 p370
1
0 1
1
0 1 113 101
468
end_operator
begin_operator
goto p397 p373
1
0 1
1
0 1 113 102
296
end_operator
begin_operator
goto p397 p396
1
0 1
1
0 1 113 112
209
end_operator
begin_operator
goto p397 p399
1
0 1
1
0 1 113 114
419
end_operator
begin_operator
goto p397 p420
1
0 1
1
0 1 113 127
468
end_operator
begin_operator
goto p397 p423
1
0 1
1
0 1 113 128
296
end_operator
begin_operator
goto p397 p424
1
0 1
1
0 1 113 129
468
end_operator
begin_operator
goto p399 p0
1
0 1
1
0 1 114 0
5989
end_operator
begin_operator
goto p399 p323
1
0 1
1
0 1 114 79
662
end_operator
begin_operator
goto p399 p347
1
0 1
1
0 1 114 90
592
end_operator
begin_operator
goto p399 p349
1
0 1
1
0 1 114 91
419
end_operator
begin_operator
goto p399 p373
1
0 1
1
0 1 114 102
296
end_operator
begin_operator
goto p399 p396
1
0 1
1
0 1 114 112
628
end_operator
begin_operator
goto p399 p397
1
0 1
1
0 1 114 113
419
end_operator
begin_operator
goto p399 p423
1
0 1
1
0 1 114 128
296
end_operator
begin_operator
goto p399 p424
1
0 1
1
0 1 114 129
209
end_operator
begin_operator
goto p400 p0
1
0 1
1
0 1 115 0
3349
end_operator
begin_operator
goto p400 p301
1
0 1
1
0 1 115 72
871
end_operator
begin_operator
goto p400 p325
1
0 1
1
0 1 115 80
628
end_operator
begin_operator
goto p400 p351
1
0 1
1
0 1 115 92
468
end_operator
begin_operator
goto p400 p353
1
0 1
1
0 1 115 93
764
end_operator
begin_operator
goto p400 p375
1
0 1
1
0 1 115 103
209
end_operator
begin_operator
goto p400 p377
1
0 1
1
0 1 115 104
468
end_operator
begin_operator
goto p400 p401
1
0 1
1
0 1 115 116
209
end_operator
begin_operator
goto p400 p403
1
0 1
1
0 1 115 117
628
end_operator
begin_operator
goto p401 p0
1
0 1
1
0 1 116 0
3383
end_operator
begin_operator
goto p401 p325
1
0 1
1
0 1 116 80
662
end_operator
begin_operator
goto p401 p351
1
0 1
1
0 1 116 92
419
end_operator
begin_operator
goto p401 p353
1
0 1
1
0 1 116 93
592
end_operator
begin_operator
goto p401 p354
1
0 1
1
0 1 116 94
764
end_operator
begin_operator
goto p401 p375
1
0 1
1
0 1 116 103
296
end_operator
begin_operator
goto p401 p377
1
0 1
1
0 1 116 104
296
end_operator
begin_operator
goto p401 p400
1
0 1
1
0 1 116 115
209
end_operator
begin_operator
goto p401 p403
1
0 1
1
0 1 116 117
419
end_operator
begin_operator
goto p403 p0
1
0 1
1
0 1 117 0
3451
end_operator
begin_operator
goto p403 p351
1
0 1
1
0 1 117 92
592
end_operator
begin_operator
goto p403 p353
1
0 1
1
0 1 117 93
419
end_operator
begin_operator
goto p403 p354
1
0 1
1
0 1 117 94
468
end_operator
begin_operator
goto p403 p377
1
0 1
1
0 1 117 104
296
end_operator
begin_operator
goto p403 p380
1
0 1
1
0 1 117 105
468
end_operator
begin_operator
goto p403 p400
1
0 1
1
0 1 117 115
628
end_operator
begin_operator
goto p403 p401
1
0 1
1
0 1 117 116
419
end_operator
begin_operator
goto p403 p405
1
0 1
1
0 1 117 118
419
end_operator
begin_operator
goto p405 p0
1
0 1
1
0 1 118 0
3519
end_operator
begin_operator
goto p405 p353
1
0 1
1
0 1 118 93
592
end_operator
begin_operator
goto p405 p354
1
0 1
1
0 1 118 94
468
end_operator
begin_operator
goto p405 p357
1
0 1
1
0 1 118 95
592
end_operator
begin_operator
goto p405 p380
1
0 1
1
0 1 118 105
209
end_operator
begin_operator
goto p405 p381
1
0 1
1
0 1 118 106
296
end_operator
begin_operator
goto p405 p403
1
0 1
1
0 1 118 117
419
end_operator
begin_operator
goto p405 p407
1
0 1
1
0 1 118 119
419
end_operator
begin_operator
goto p405 p408
1
0 1
1
0 1 118 120
628
end_operator
begin_operator
goto p407 p0
1
0 1
1
0 1 119 0
3664
end_operator
begin_operator
goto p407 p333
1
0 1
1
0 1 119 81
662
end_operator
begin_operator
goto p407 p357
1
0 1
1
0 1 119 95
419
end_operator
begin_operator
goto p407 p358
1
0 1
1
0 1 119 96
468
end_operator
begin_operator
goto p407 p380
1
0 1
1
0 1 119 105
468
end_operator
begin_operator
goto p407 p381
1
0 1
1
0 1 119 106
296
end_operator
begin_operator
goto p407 p405
1
0 1
1
0 1 119 118
419
end_operator
begin_operator
goto p407 p408
1
0 1
1
0 1 119 120
209
end_operator
begin_operator
goto p407 p410
1
0 1
1
0 1 119 121
628
end_operator
begin_operator
goto p408 p0
1
0 1
1
0 1 120 0
3745
end_operator
begin_operator
goto p408 p333
1
0 1
1
0 1 120 81
628
end_operator
begin_operator
goto p408 p357
1
0 1
1
0 1 120 95
468
end_operator
begin_operator
goto p408 p358
1
0 1
1
0 1 120 96
419
end_operator
begin_operator
goto p408 p360
1
0 1
1
0 1 120 97
592
end_operator
begin_operator
goto p408 p381
1
0 1
1
0 1 120 106
468
end_operator
begin_operator
goto p408 p405
1
0 1
1
0 1 120 118
628
end_operator
begin_operator
goto p408 p407
1
0 1
1
0 1 120 119
209
end_operator
begin_operator
goto p408 p410
1
0 1
1
0 1 120 121
419
end_operator
begin_operator
goto p410 p0
1
0 1
1
0 1 121 0
3993
end_operator
begin_operator
goto p410 p336
1
0 1
1
0 1 121 82
662
end_operator
begin_operator
goto p410 p358
1
0 1
1
0 1 121 96
592
end_operator
begin_operator
goto p410 p360
1
0 1
1
0 1 121 97
419
end_operator
begin_operator
goto p410 p386
1
0 1
1
0 1 121 107
296
end_operator
begin_operator
goto p410 p388
1
0 1
1
0 1 121 108
662
end_operator
begin_operator
goto p410 p407
1
0 1
1
0 1 121 119
628
end_operator
begin_operator
goto p410 p408
1
0 1
1
0 1 121 120
419
end_operator
begin_operator
goto p410 p412
1
0 1
1
0 1 121 122
419
end_operator
begin_operator
goto p412 p0
1
0 1
1
0 1 122 0
4241
end_operator
begin_operator
goto p412 p336
1
0 1
1
0 1 122 82
662
end_operator
begin_operator
goto p412 p360
1
0 1
1
0 1 122 97
592
end_operator
begin_operator
goto p412 p386
1
0 1
1
0 1 122 107
296
end_operator
begin_operator
goto p412 p388
1
0 1
1
0 1 122 108
296
end_operator
begin_operator
goto p412 p389
1
0 1
1
0 1 122 109
468
end_operator
begin_operator
goto p412 p410
1
0 1
1
0 1 122 121
419
end_operator
begin_operator
goto p412 p414
1
0 1
1
0 1 122 123
419
end_operator
begin_operator
goto p412 p415
1
0 1
1
0 1 122 124
628
end_operator
begin_operator
goto p414 p0
1
0 1
1
0 1 123 0
4489
end_operator
begin_operator
goto p414 p338
1
0 1
1
0 1 123 83
662
end_operator
begin_operator
goto p414 p339
1
0 1
1
0 1 123 84
628
end_operator
begin_operator
goto p414 p365
1
0 1
1
0 1 123 98
468
end_operator
begin_operator
goto p414 p388
1
0 1
1
0 1 123 108
296
end_operator
begin_operator
goto p414 p389
1
0 1
1
0 1 123 109
209
end_operator
begin_operator
goto p414 p412
1
0 1
1
0 1 123 122
419
end_operator
begin_operator
goto p414 p415
1
0 1
1
0 1 123 124
209
end_operator
begin_operator
goto p414 p416
1
0 1
1
0 1 123 125
419
end_operator
begin_operator
goto p415 p0
1
0 1
1
0 1 124 0
4613
end_operator
begin_operator
goto p415 p365
1
0 1
1
0 1 124 98
419
end_operator
begin_operator
goto p415 p388
1
0 1
1
0 1 124 108
468
end_operator
begin_operator
goto p415 p389
1
0 1
1
0 1 124 109
296
end_operator
begin_operator
goto p415 p392
1
0 1
1
0 1 124 110
468
end_operator
begin_operator
goto p415 p412
1
0 1
1
0 1 124 122
628
end_operator
begin_operator
goto p415 p414
1
0 1
1
0 1 124 123
209
end_operator
begin_operator
goto p415 p416
1
0 1
1
0 1 124 125
209
end_operator
begin_operator
goto p415 p418
1
0 1
1
0 1 124 126
628
end_operator
begin_operator
goto p416 p0
1
0 1
1
0 1 125 0
4737
end_operator
begin_operator
goto p416 p341
1
0 1
1
0 1 125 86
628
end_operator
begin_operator
goto p416 p365
1
0 1
1
0 1 125 98
468
end_operator
begin_operator
goto p416 p368
1
0 1
1
0 1 125 99
592
end_operator
begin_operator
goto p416 p389
1
0 1
1
0 1 125 109
468
end_operator
begin_operator
goto p416 p392
1
0 1
1
0 1 125 110
296
end_operator
begin_operator
goto p416 p414
1
0 1
1
0 1 125 123
419
end_operator
begin_operator
goto p416 p415
1
0 1
1
0 1 125 124
209
end_operator
begin_operator
goto p416 p418
1
0 1
1
0 1 125 126
419
end_operator
begin_operator
goto p418 p0
1
0 1
1
0 1 126 0
5081
end_operator
begin_operator
goto p418 p368
1
0 1
1
0 1 126 99
419
end_operator
begin_operator
goto p418 p370
1
0 1
1
0 1 126 101
592
end_operator
begin_operator
goto p418 p392
1
0 1
1
0 1 126 110
296
end_operator
begin_operator
goto p418 p394
1
0 1
1
0 1 126 111
296
end_operator
begin_operator
goto p418 p396
1
0 1
1
0 1 126 112
662
end_operator
begin_operator
goto p418 p415
1
0 1
1
0 1 126 124
628
end_operator
begin_operator
goto p418 p416
1
0 1
1
0 1 126 125
419
end_operator
begin_operator
goto p418 p420
1
0 1
1
0 1 126 127
419
end_operator
begin_operator
goto p420 p0
1
0 1
1
0 1 127 0
5425
end_operator
begin_operator
goto p420 p368
1
0 1
1
0 1 127 99
592
end_operator
begin_operator
goto p420 p370
1
0 1
1
0 1 127 101
419
end_operator
begin_operator
goto p420 p392
1
0 1
1
0 1 127 110
662
end_operator
begin_operator
goto p420 p394
1
0 1
1
0 1 127 111
296
end_operator
begin_operator
goto p420 p396
1
0 1
1
0 1 127 112
296
end_operator
begin_operator
goto p420 p397
1
0 1
1
0 1 127 113
468
end_operator
begin_operator
goto p420 p418
1
0 1
1
0 1 127 126
419
end_operator
begin_operator
goto p420 p423
1
0 1
1
0 1 127 128
628
end_operator
begin_operator
goto p423 p0
1
0 1
1
0 1 128 0
5941
end_operator
begin_operator
goto p423 p347
1
0 1
1
0 1 128 90
662
end_operator
begin_operator
goto p423 p349
1
0 1
1
0 1 128 91
662
end_operator
begin_operator
goto p423 p373
1
0 1
1
0 1 128 102
419
end_operator
begin_operator
goto p423 p396
1
0 1
1
0 1 128 112
468
end_operator
begin_operator
goto p423 p397
1
0 1
1
0 1 128 113
296
end_operator
begin_operator
goto p423 p399
1
0 1
1
0 1 128 114
296
end_operator
begin_operator
goto p423 p420
1
0 1
1
0 1 128 127
628
end_operator
begin_operator
goto p423 p424
1
0 1
1
0 1 128 129
209
end_operator
begin_operator
goto p424 p0
1
0 1
1
0 1 129 0
6113
end_operator
begin_operator
goto p424 p347
1
0 1
1
0 1 129 90
764
end_operator
begin_operator
goto p424 p349
1
0 1
1
0 1 129 91
628
end_operator
begin_operator
goto p424 p373
1
0 1
1
0 1 129 102
468
end_operator
begin_operator
goto p424 p396
1
0 1
1
0 1 129 112
662
end_operator
begin_operator
goto p424 p397
1
0 1
1
0 1 129 113
468
end_operator
begin_operator
goto p424 p399
1
0 1
1
0 1 129 114
209
end_operator
begin_operator
goto p424 p420
1
0 1
1
0 1 129 127
837
end_operator
begin_operator
goto p424 p423
1
0 1
1
0 1 129 128
209
end_operator
begin_operator
goto p45 p0
1
0 1
1
0 1 130 0
4221
end_operator
begin_operator
goto p45 p19
1
0 1
1
0 1 130 29
296
end_operator
begin_operator
goto p45 p21
1
0 1
1
0 1 130 35
296
end_operator
begin_operator
goto p45 p22
1
0 1
1
0 1 130 41
468
end_operator
begin_operator
goto p45 p68
1
0 1
1
0 1 130 137
468
end_operator
begin_operator
goto p45 p69
1
0 1
1
0 1 130 138
296
end_operator
begin_operator
goto p45 p71
1
0 1
1
0 1 130 140
296
end_operator
begin_operator
goto p45 p72
1
0 1
1
0 1 130 141
468
end_operator
begin_operator
goto p45 p95
1
0 1
1
0 1 130 149
419
end_operator
begin_operator
goto p48 p0
1
0 1
1
0 1 131 0
4849
end_operator
begin_operator
goto p48 p21
1
0 1
1
0 1 131 35
468
end_operator
begin_operator
goto p48 p22
1
0 1
1
0 1 131 41
296
end_operator
begin_operator
goto p48 p24
1
0 1
1
0 1 131 51
296
end_operator
begin_operator
goto p48 p71
1
0 1
1
0 1 131 140
468
end_operator
begin_operator
goto p48 p72
1
0 1
1
0 1 131 141
296
end_operator
begin_operator
goto p48 p74
1
0 1
1
0 1 131 142
296
end_operator
begin_operator
goto p48 p97
1
0 1
1
0 1 131 150
468
end_operator
begin_operator
goto p48 p99
1
0 1
1
0 1 131 151
468
end_operator
begin_operator
goto p5 p0
1
0 1
1
0 1 132 0
1047
end_operator
begin_operator
goto p5 p105
1
0 1
1
0 1 132 2
837
end_operator
begin_operator
goto p5 p106
1
0 1
1
0 1 132 3
871
end_operator
begin_operator
goto p5 p31
1
0 1
1
0 1 132 75
296
end_operator
begin_operator
goto p5 p34
1
0 1
1
0 1 132 85
871
end_operator
begin_operator
goto p5 p7
1
0 1
1
0 1 132 139
419
end_operator
begin_operator
goto p5 p8
1
0 1
1
0 1 132 143
628
end_operator
begin_operator
goto p5 p81
1
0 1
1
0 1 132 144
662
end_operator
begin_operator
goto p61 p0
1
0 1
1
0 1 133 0
2371
end_operator
begin_operator
goto p61 p10
1
0 1
1
0 1 133 1
468
end_operator
begin_operator
goto p61 p11
1
0 1
1
0 1 133 5
419
end_operator
begin_operator
goto p61 p13
1
0 1
1
0 1 133 11
592
end_operator
begin_operator
goto p61 p34
1
0 1
1
0 1 133 85
468
end_operator
begin_operator
goto p61 p37
1
0 1
1
0 1 133 100
296
end_operator
begin_operator
goto p61 p84
1
0 1
1
0 1 133 145
468
end_operator
begin_operator
goto p61 p85
1
0 1
1
0 1 133 146
296
end_operator
begin_operator
goto p61 p88
1
0 1
1
0 1 133 147
468
end_operator
begin_operator
goto p64 p0
1
0 1
1
0 1 134 0
2999
end_operator
begin_operator
goto p64 p113
1
0 1
1
0 1 134 6
468
end_operator
begin_operator
goto p64 p115
1
0 1
1
0 1 134 7
468
end_operator
begin_operator
goto p64 p13
1
0 1
1
0 1 134 11
468
end_operator
begin_operator
goto p64 p15
1
0 1
1
0 1 134 17
468
end_operator
begin_operator
goto p64 p37
1
0 1
1
0 1 134 100
468
end_operator
begin_operator
goto p64 p66
1
0 1
1
0 1 134 135
419
end_operator
begin_operator
goto p64 p88
1
0 1
1
0 1 134 147
296
end_operator
begin_operator
goto p64 p90
1
0 1
1
0 1 134 148
296
end_operator
begin_operator
goto p66 p0
1
0 1
1
0 1 135 0
3417
end_operator
begin_operator
goto p66 p115
1
0 1
1
0 1 135 7
468
end_operator
begin_operator
goto p66 p117
1
0 1
1
0 1 135 8
468
end_operator
begin_operator
goto p66 p16
1
0 1
1
0 1 135 22
419
end_operator
begin_operator
goto p66 p17
1
0 1
1
0 1 135 24
468
end_operator
begin_operator
goto p66 p64
1
0 1
1
0 1 135 134
419
end_operator
begin_operator
goto p66 p67
1
0 1
1
0 1 135 136
209
end_operator
begin_operator
goto p66 p68
1
0 1
1
0 1 135 137
419
end_operator
begin_operator
goto p66 p90
1
0 1
1
0 1 135 148
296
end_operator
begin_operator
goto p67 p0
1
0 1
1
0 1 136 0
3627
end_operator
begin_operator
goto p67 p117
1
0 1
1
0 1 136 8
419
end_operator
begin_operator
goto p67 p15
1
0 1
1
0 1 136 17
592
end_operator
begin_operator
goto p67 p16
1
0 1
1
0 1 136 22
468
end_operator
begin_operator
goto p67 p17
1
0 1
1
0 1 136 24
419
end_operator
begin_operator
goto p67 p66
1
0 1
1
0 1 136 135
209
end_operator
begin_operator
goto p67 p68
1
0 1
1
0 1 136 137
209
end_operator
begin_operator
goto p67 p69
1
0 1
1
0 1 136 138
419
end_operator
begin_operator
goto p67 p90
1
0 1
1
0 1 136 148
468
end_operator
begin_operator
goto p68 p0
1
0 1
1
0 1 137 0
3836
end_operator
begin_operator
goto p68 p117
1
0 1
1
0 1 137 8
468
end_operator
begin_operator
goto p68 p17
1
0 1
1
0 1 137 24
468
end_operator
begin_operator
goto p68 p19
1
0 1
1
0 1 137 29
468
end_operator
begin_operator
goto p68 p45
1
0 1
1
0 1 137 130
468
end_operator
begin_operator
goto p68 p66
1
0 1
1
0 1 137 135
419
end_operator
begin_operator
goto p68 p67
1
0 1
1
0 1 137 136
209
end_operator
begin_operator
goto p68 p69
1
0 1
1
0 1 137 138
209
end_operator
begin_operator
goto p68 p95
1
0 1
1
0 1 137 149
468
end_operator
begin_operator
goto p69 p0
1
0 1
1
0 1 138 0
4045
end_operator
begin_operator
goto p69 p117
1
0 1
1
0 1 138 8
592
end_operator
begin_operator
goto p69 p121
1
0 1
1
0 1 138 9
592
end_operator
begin_operator
goto p69 p19
1
0 1
1
0 1 138 29
419
end_operator
begin_operator
goto p69 p45
1
0 1
1
0 1 138 130
296
end_operator
begin_operator
goto p69 p67
1
0 1
1
0 1 138 136
419
end_operator
begin_operator
goto p69 p68
1
0 1
1
0 1 138 137
209
end_operator
begin_operator
goto p69 p71
1
0 1
1
0 1 138 140
419
end_operator
begin_operator
goto p69 p95
1
0 1
1
0 1 138 149
296
end_operator
begin_operator
goto p7 p0
1
0 1
1
0 1 139 0
1465
end_operator
begin_operator
goto p7 p10
1
0 1
1
0 1 139 1
628
end_operator
begin_operator
goto p7 p11
1
0 1
1
0 1 139 5
837
end_operator
begin_operator
goto p7 p31
1
0 1
1
0 1 139 75
296
end_operator
begin_operator
goto p7 p34
1
0 1
1
0 1 139 85
468
end_operator
begin_operator
goto p7 p5
1
0 1
1
0 1 139 132
419
end_operator
begin_operator
goto p7 p8
1
0 1
1
0 1 139 143
209
end_operator
begin_operator
goto p7 p81
1
0 1
1
0 1 139 144
662
end_operator
begin_operator
goto p7 p84
1
0 1
1
0 1 139 145
764
end_operator
begin_operator
goto p71 p0
1
0 1
1
0 1 140 0
4464
end_operator
begin_operator
goto p71 p121
1
0 1
1
0 1 140 9
419
end_operator
begin_operator
goto p71 p21
1
0 1
1
0 1 140 35
419
end_operator
begin_operator
goto p71 p45
1
0 1
1
0 1 140 130
296
end_operator
begin_operator
goto p71 p48
1
0 1
1
0 1 140 131
468
end_operator
begin_operator
goto p71 p69
1
0 1
1
0 1 140 138
419
end_operator
begin_operator
goto p71 p72
1
0 1
1
0 1 140 141
209
end_operator
begin_operator
goto p71 p95
1
0 1
1
0 1 140 149
296
end_operator
begin_operator
goto p71 p97
1
0 1
1
0 1 140 150
296
end_operator
begin_operator
goto p72 p0
1
0 1
1
0 1 141 0
4673
end_operator
begin_operator
goto p72 p121
1
0 1
1
0 1 141 9
468
end_operator
begin_operator
goto p72 p22
1
0 1
1
0 1 141 41
419
end_operator
begin_operator
goto p72 p45
1
0 1
1
0 1 141 130
468
end_operator
begin_operator
goto p72 p48
1
0 1
1
0 1 141 131
296
end_operator
begin_operator
goto p72 p71
1
0 1
1
0 1 141 140
209
end_operator
begin_operator
goto p72 p74
1
0 1
1
0 1 141 142
419
end_operator
begin_operator
goto p72 p95
1
0 1
1
0 1 141 149
468
end_operator
begin_operator
goto p72 p97
1
0 1
1
0 1 141 150
209
end_operator
begin_operator
goto p74 p0
1
0 1
1
0 1 142 0
5092
end_operator
begin_operator
goto p74 p123
1
0 1
1
0 1 142 10
468
end_operator
begin_operator
goto p74 p149
1
0 1
1
0 1 142 16
628
end_operator
begin_operator
goto p74 p22
1
0 1
1
0 1 142 41
592
end_operator
begin_operator
goto p74 p24
1
0 1
1
0 1 142 51
419
end_operator
begin_operator
goto p74 p48
1
0 1
1
0 1 142 131
296
end_operator
begin_operator
goto p74 p72
1
0 1
1
0 1 142 141
419
end_operator
begin_operator
goto p74 p97
1
0 1
1
0 1 142 150
468
end_operator
begin_operator
goto p74 p99
1
0 1
1
0 1 142 151
209
end_operator
begin_operator
goto p8 p0
1
0 1
1
0 1 143 0
1675
end_operator
begin_operator
goto p8 p10
1
0 1
1
0 1 143 1
419
end_operator
begin_operator
goto p8 p11
1
0 1
1
0 1 143 5
628
end_operator
begin_operator
goto p8 p31
1
0 1
1
0 1 143 75
468
end_operator
begin_operator
goto p8 p34
1
0 1
1
0 1 143 85
296
end_operator
begin_operator
goto p8 p5
1
0 1
1
0 1 143 132
628
end_operator
begin_operator
goto p8 p61
1
0 1
1
0 1 143 133
764
end_operator
begin_operator
goto p8 p7
1
0 1
1
0 1 143 139
209
end_operator
begin_operator
goto p8 p84
1
0 1
1
0 1 143 145
662
end_operator
begin_operator
goto p81 p0
1
0 1
1
0 1 144 0
1404
end_operator
begin_operator
goto p81 p105
1
0 1
1
0 1 144 2
296
end_operator
begin_operator
goto p81 p106
1
0 1
1
0 1 144 3
209
end_operator
begin_operator
goto p81 p108
1
0 1
1
0 1 144 4
468
end_operator
begin_operator
goto p81 p155
1
0 1
1
0 1 144 20
662
end_operator
begin_operator
goto p81 p31
1
0 1
1
0 1 144 75
419
end_operator
begin_operator
goto p81 p5
1
0 1
1
0 1 144 132
662
end_operator
begin_operator
goto p81 p7
1
0 1
1
0 1 144 139
662
end_operator
begin_operator
goto p81 p84
1
0 1
1
0 1 144 145
628
end_operator
begin_operator
goto p84 p0
1
0 1
1
0 1 145 0
1986
end_operator
begin_operator
goto p84 p10
1
0 1
1
0 1 145 1
662
end_operator
begin_operator
goto p84 p108
1
0 1
1
0 1 145 4
296
end_operator
begin_operator
goto p84 p135
1
0 1
1
0 1 145 12
468
end_operator
begin_operator
goto p84 p136
1
0 1
1
0 1 145 13
592
end_operator
begin_operator
goto p84 p34
1
0 1
1
0 1 145 85
419
end_operator
begin_operator
goto p84 p61
1
0 1
1
0 1 145 133
468
end_operator
begin_operator
goto p84 p81
1
0 1
1
0 1 145 144
628
end_operator
begin_operator
goto p84 p85
1
0 1
1
0 1 145 146
209
end_operator
begin_operator
goto p85 p0
1
0 1
1
0 1 146 0
2195
end_operator
begin_operator
goto p85 p10
1
0 1
1
0 1 146 1
628
end_operator
begin_operator
goto p85 p108
1
0 1
1
0 1 146 4
468
end_operator
begin_operator
goto p85 p135
1
0 1
1
0 1 146 12
419
end_operator
begin_operator
goto p85 p136
1
0 1
1
0 1 146 13
468
end_operator
begin_operator
goto p85 p34
1
0 1
1
0 1 146 85
468
end_operator
begin_operator
goto p85 p37
1
0 1
1
0 1 146 100
592
end_operator
begin_operator
goto p85 p61
1
0 1
1
0 1 146 133
296
end_operator
begin_operator
goto p85 p84
1
0 1
1
0 1 146 145
209
end_operator
begin_operator
goto p88 p0
1
0 1
1
0 1 147 0
2823
end_operator
begin_operator
goto p88 p113
1
0 1
1
0 1 147 6
209
end_operator
begin_operator
goto p88 p115
1
0 1
1
0 1 147 7
468
end_operator
begin_operator
goto p88 p13
1
0 1
1
0 1 147 11
628
end_operator
begin_operator
goto p88 p136
1
0 1
1
0 1 147 13
592
end_operator
begin_operator
goto p88 p37
1
0 1
1
0 1 147 100
468
end_operator
begin_operator
goto p88 p61
1
0 1
1
0 1 147 133
468
end_operator
begin_operator
goto p88 p64
1
0 1
1
0 1 147 134
296
end_operator
begin_operator
goto p88 p90
1
0 1
1
0 1 147 148
419
end_operator
begin_operator
goto p90 p0
1
0 1
1
0 1 148 0
3242
end_operator
begin_operator
goto p90 p113
1
0 1
1
0 1 148 6
468
end_operator
begin_operator
goto p90 p115
1
0 1
1
0 1 148 7
209
end_operator
begin_operator
goto p90 p117
1
0 1
1
0 1 148 8
468
end_operator
begin_operator
goto p90 p15
1
0 1
1
0 1 148 17
628
end_operator
begin_operator
goto p90 p64
1
0 1
1
0 1 148 134
296
end_operator
begin_operator
goto p90 p66
1
0 1
1
0 1 148 135
296
end_operator
begin_operator
goto p90 p67
1
0 1
1
0 1 148 136
468
end_operator
begin_operator
goto p90 p88
1
0 1
1
0 1 148 147
419
end_operator
begin_operator
goto p95 p0
1
0 1
1
0 1 149 0
4289
end_operator
begin_operator
goto p95 p121
1
0 1
1
0 1 149 9
296
end_operator
begin_operator
goto p95 p147
1
0 1
1
0 1 149 15
592
end_operator
begin_operator
goto p95 p45
1
0 1
1
0 1 149 130
419
end_operator
begin_operator
goto p95 p68
1
0 1
1
0 1 149 137
468
end_operator
begin_operator
goto p95 p69
1
0 1
1
0 1 149 138
296
end_operator
begin_operator
goto p95 p71
1
0 1
1
0 1 149 140
296
end_operator
begin_operator
goto p95 p72
1
0 1
1
0 1 149 141
468
end_operator
begin_operator
goto p95 p97
1
0 1
1
0 1 149 150
419
end_operator
begin_operator
goto p97 p0
1
0 1
1
0 1 150 0
4707
end_operator
begin_operator
goto p97 p121
1
0 1
1
0 1 150 9
296
end_operator
begin_operator
goto p97 p123
1
0 1
1
0 1 150 10
296
end_operator
begin_operator
goto p97 p147
1
0 1
1
0 1 150 15
419
end_operator
begin_operator
goto p97 p71
1
0 1
1
0 1 150 140
296
end_operator
begin_operator
goto p97 p72
1
0 1
1
0 1 150 141
209
end_operator
begin_operator
goto p97 p74
1
0 1
1
0 1 150 142
468
end_operator
begin_operator
goto p97 p95
1
0 1
1
0 1 150 149
419
end_operator
begin_operator
goto p97 p99
1
0 1
1
0 1 150 151
419
end_operator
begin_operator
goto p99 p0
1
0 1
1
0 1 151 0
5126
end_operator
begin_operator
goto p99 p123
1
0 1
1
0 1 151 10
296
end_operator
begin_operator
goto p99 p147
1
0 1
1
0 1 151 15
592
end_operator
begin_operator
goto p99 p149
1
0 1
1
0 1 151 16
419
end_operator
begin_operator
goto p99 p24
1
0 1
1
0 1 151 51
628
end_operator
begin_operator
goto p99 p48
1
0 1
1
0 1 151 131
468
end_operator
begin_operator
goto p99 p72
1
0 1
1
0 1 151 141
468
end_operator
begin_operator
goto p99 p74
1
0 1
1
0 1 151 142
209
end_operator
begin_operator
goto p99 p97
1
0 1
1
0 1 151 150
419
end_operator
begin_operator
observe p10
2
1 1
0 1
1
0 300 -1 0
251
end_operator
begin_operator
observe p105
2
1 2
0 1
1
0 298 -1 0
251
end_operator
begin_operator
observe p106
2
1 3
0 1
1
0 296 -1 0
251
end_operator
begin_operator
observe p108
2
1 4
0 1
1
0 294 -1 0
251
end_operator
begin_operator
observe p11
2
1 5
0 1
1
0 292 -1 0
251
end_operator
begin_operator
observe p113
2
1 6
0 1
1
0 290 -1 0
251
end_operator
begin_operator
observe p115
2
1 7
0 1
1
0 288 -1 0
251
end_operator
begin_operator
observe p117
2
1 8
0 1
1
0 286 -1 0
251
end_operator
begin_operator
observe p121
2
1 9
0 1
1
0 284 -1 0
251
end_operator
begin_operator
observe p123
2
1 10
0 1
1
0 282 -1 0
251
end_operator
begin_operator
observe p13
2
1 11
0 1
1
0 280 -1 0
251
end_operator
begin_operator
observe p135
2
1 12
0 1
1
0 278 -1 0
251
end_operator
begin_operator
observe p136
2
1 13
0 1
1
0 276 -1 0
251
end_operator
begin_operator
observe p143
2
1 14
0 1
1
0 274 -1 0
251
end_operator
begin_operator
observe p147
2
1 15
0 1
1
0 272 -1 0
251
end_operator
begin_operator
observe p149
2
1 16
0 1
1
0 270 -1 0
251
end_operator
begin_operator
observe p15
2
1 17
0 1
1
0 268 -1 0
251
end_operator
begin_operator
observe p150
2
1 18
0 1
1
0 266 -1 0
251
end_operator
begin_operator
observe p155
2
1 20
0 1
1
0 264 -1 0
251
end_operator
begin_operator
observe p158
2
1 21
0 1
1
0 262 -1 0
251
end_operator
begin_operator
observe p16
2
1 22
0 1
1
0 260 -1 0
251
end_operator
begin_operator
observe p169
2
1 23
0 1
1
0 258 -1 0
251
end_operator
begin_operator
observe p17
2
1 24
0 1
1
0 256 -1 0
251
end_operator
begin_operator
observe p173
2
1 25
0 1
1
0 254 -1 0
251
end_operator
begin_operator
observe p182
2
1 26
0 1
1
0 252 -1 0
251
end_operator
begin_operator
observe p187
2
1 27
0 1
1
0 250 -1 0
251
end_operator
begin_operator
observe p189
2
1 28
0 1
1
0 248 -1 0
251
end_operator
begin_operator
observe p19
2
1 29
0 1
1
0 246 -1 0
251
end_operator
begin_operator
observe p191
2
1 30
0 1
1
0 244 -1 0
251
end_operator
begin_operator
observe p194
2
1 31
0 1
1
0 242 -1 0
251
end_operator
begin_operator
observe p196
2
1 32
0 1
1
0 240 -1 0
251
end_operator
begin_operator
observe p199
2
1 33
0 1
1
0 238 -1 0
251
end_operator
begin_operator
observe p205
2
1 34
0 1
1
0 236 -1 0
251
end_operator
begin_operator
observe p21
2
1 35
0 1
1
0 234 -1 0
251
end_operator
begin_operator
observe p211
2
1 36
0 1
1
0 232 -1 0
251
end_operator
begin_operator
observe p213
2
1 37
0 1
1
0 230 -1 0
251
end_operator
begin_operator
observe p214
2
1 38
0 1
1
0 228 -1 0
251
end_operator
begin_operator
observe p216
2
1 39
0 1
1
0 226 -1 0
251
end_operator
begin_operator
observe p218
2
1 40
0 1
1
0 224 -1 0
251
end_operator
begin_operator
observe p22
2
1 41
0 1
1
0 222 -1 0
251
end_operator
begin_operator
observe p220
2
1 42
0 1
1
0 220 -1 0
251
end_operator
begin_operator
observe p222
2
1 43
0 1
1
0 218 -1 0
251
end_operator
begin_operator
observe p223
2
1 44
0 1
1
0 216 -1 0
251
end_operator
begin_operator
observe p226
2
1 45
0 1
1
0 214 -1 0
251
end_operator
begin_operator
observe p231
2
1 46
0 1
1
0 212 -1 0
251
end_operator
begin_operator
observe p233
2
1 47
0 1
1
0 210 -1 0
251
end_operator
begin_operator
observe p234
2
1 48
0 1
1
0 208 -1 0
251
end_operator
begin_operator
observe p236
2
1 49
0 1
1
0 206 -1 0
251
end_operator
begin_operator
observe p238
2
1 50
0 1
1
0 204 -1 0
251
end_operator
begin_operator
observe p24
2
1 51
0 1
1
0 202 -1 0
251
end_operator
begin_operator
observe p240
2
1 52
0 1
1
0 200 -1 0
251
end_operator
begin_operator
observe p243
2
1 53
0 1
1
0 198 -1 0
251
end_operator
begin_operator
observe p244
2
1 54
0 1
1
0 196 -1 0
251
end_operator
begin_operator
observe p246
2
1 55
0 1
1
0 194 -1 0
251
end_operator
begin_operator
observe p248
2
1 56
0 1
1
0 192 -1 0
251
end_operator
begin_operator
observe p249
2
1 57
0 1
1
0 190 -1 0
251
end_operator
begin_operator
observe p253
2
1 58
0 1
1
0 188 -1 0
251
end_operator
begin_operator
observe p255
2
1 59
0 1
1
0 186 -1 0
251
end_operator
begin_operator
observe p256
2
1 60
0 1
1
0 184 -1 0
251
end_operator
begin_operator
observe p262
2
1 61
0 1
1
0 182 -1 0
251
end_operator
begin_operator
observe p267
2
1 62
0 1
1
0 180 -1 0
251
end_operator
begin_operator
observe p273
2
1 63
0 1
1
0 178 -1 0
251
end_operator
begin_operator
observe p279
2
1 64
0 1
1
0 176 -1 0
251
end_operator
begin_operator
observe p283
2
1 65
0 1
1
0 174 -1 0
251
end_operator
begin_operator
observe p284
2
1 66
0 1
1
0 172 -1 0
251
end_operator
begin_operator
observe p288
2
1 67
0 1
1
0 170 -1 0
251
end_operator
begin_operator
observe p289
2
1 68
0 1
1
0 168 -1 0
251
end_operator
begin_operator
observe p293
2
1 69
0 1
1
0 166 -1 0
251
end_operator
begin_operator
observe p297
2
1 70
0 1
1
0 164 -1 0
251
end_operator
begin_operator
observe p299
2
1 71
0 1
1
0 162 -1 0
251
end_operator
begin_operator
observe p301
2
1 72
0 1
1
0 160 -1 0
251
end_operator
begin_operator
observe p303
2
1 73
0 1
1
0 158 -1 0
251
end_operator
begin_operator
observe p309
2
1 74
0 1
1
0 156 -1 0
251
end_operator
begin_operator
observe p31
2
1 75
0 1
1
0 154 -1 0
251
end_operator
begin_operator
observe p314
2
1 76
0 1
1
0 152 -1 0
251
end_operator
begin_operator
observe p319
2
1 77
0 1
1
0 150 -1 0
251
end_operator
begin_operator
observe p320
2
1 78
0 1
1
0 148 -1 0
251
end_operator
begin_operator
observe p323
2
1 79
0 1
1
0 146 -1 0
251
end_operator
begin_operator
observe p325
2
1 80
0 1
1
0 144 -1 0
251
end_operator
begin_operator
observe p333
2
1 81
0 1
1
0 142 -1 0
251
end_operator
begin_operator
observe p336
2
1 82
0 1
1
0 140 -1 0
251
end_operator
begin_operator
observe p338
2
1 83
0 1
1
0 138 -1 0
251
end_operator
begin_operator
observe p339
2
1 84
0 1
1
0 136 -1 0
251
end_operator
begin_operator
observe p34
2
1 85
0 1
1
0 134 -1 0
251
end_operator
begin_operator
observe p341
2
1 86
0 1
1
0 132 -1 0
251
end_operator
begin_operator
observe p342
2
1 87
0 1
1
0 130 -1 0
251
end_operator
begin_operator
observe p344
2
1 88
0 1
1
0 128 -1 0
251
end_operator
begin_operator
observe p346
2
1 89
0 1
1
0 126 -1 0
251
end_operator
begin_operator
observe p347
2
1 90
0 1
1
0 124 -1 0
251
end_operator
begin_operator
observe p349
2
1 91
0 1
1
0 122 -1 0
251
end_operator
begin_operator
observe p351
2
1 92
0 1
1
0 120 -1 0
251
end_operator
begin_operator
observe p353
2
1 93
0 1
1
0 118 -1 0
251
end_operator
begin_operator
observe p354
2
1 94
0 1
1
0 116 -1 0
251
end_operator
begin_operator
observe p357
2
1 95
0 1
1
0 114 -1 0
251
end_operator
begin_operator
observe p358
2
1 96
0 1
1
0 112 -1 0
251
end_operator
begin_operator
observe p360
2
1 97
0 1
1
0 110 -1 0
251
end_operator
begin_operator
observe p365
2
1 98
0 1
1
0 108 -1 0
251
end_operator
begin_operator
observe p368
2
1 99
0 1
1
0 106 -1 0
251
end_operator
begin_operator
observe p37
2
1 100
0 1
1
0 104 -1 0
251
end_operator
begin_operator
observe p370
2
1 101
0 1
1
0 102 -1 0
251
end_operator
begin_operator
observe p373
2
1 102
0 1
1
0 100 -1 0
251
end_operator
begin_operator
observe p375
2
1 103
0 1
1
0 98 -1 0
251
end_operator
begin_operator
observe p377
2
1 104
0 1
1
0 96 -1 0
251
end_operator
begin_operator
observe p380
2
1 105
0 1
1
0 94 -1 0
251
end_operator
begin_operator
observe p381
2
1 106
0 1
1
0 92 -1 0
251
end_operator
begin_operator
observe p386
2
1 107
0 1
1
0 90 -1 0
251
end_operator
begin_operator
observe p388
2
1 108
0 1
1
0 88 -1 0
251
end_operator
begin_operator
observe p389
2
1 109
0 1
1
0 86 -1 0
251
end_operator
begin_operator
observe p392
2
1 110
0 1
1
0 84 -1 0
251
end_operator
begin_operator
observe p394
2
1 111
0 1
1
0 82 -1 0
251
end_operator
begin_operator
observe p396
2
1 112
0 1
1
0 80 -1 0
251
end_operator
begin_operator
observe p397
2
1 113
0 1
1
0 78 -1 0
251
end_operator
begin_operator
observe p399
2
1 114
0 1
1
0 76 -1 0
251
end_operator
begin_operator
observe p400
2
1 115
0 1
1
0 74 -1 0
251
end_operator
begin_operator
observe p401
2
1 116
0 1
1
0 72 -1 0
251
end_operator
begin_operator
observe p403
2
1 117
0 1
1
0 70 -1 0
251
end_operator
begin_operator
observe p405
2
1 118
0 1
1
0 68 -1 0
251
end_operator
begin_operator
observe p407
2
1 119
0 1
1
0 66 -1 0
251
end_operator
begin_operator
observe p408
2
1 120
0 1
1
0 64 -1 0
251
end_operator
begin_operator
observe p410
2
1 121
0 1
1
0 62 -1 0
251
end_operator
begin_operator
observe p412
2
1 122
0 1
1
0 60 -1 0
251
end_operator
begin_operator
observe p414
2
1 123
0 1
1
0 58 -1 0
251
end_operator
begin_operator
observe p415
2
1 124
0 1
1
0 56 -1 0
251
end_operator
begin_operator
observe p416
2
1 125
0 1
1
0 54 -1 0
251
end_operator
begin_operator
observe p418
2
1 126
0 1
1
0 52 -1 0
251
end_operator
begin_operator
observe p420
2
1 127
0 1
1
0 50 -1 0
251
end_operator
begin_operator
observe p423
2
1 128
0 1
1
0 48 -1 0
251
end_operator
begin_operator
observe p424
2
1 129
0 1
1
0 46 -1 0
251
end_operator
begin_operator
observe p45
2
1 130
0 1
1
0 44 -1 0
251
end_operator
begin_operator
observe p48
2
1 131
0 1
1
0 42 -1 0
251
end_operator
begin_operator
observe p5
2
1 132
0 1
1
0 40 -1 0
251
end_operator
begin_operator
observe p61
2
1 133
0 1
1
0 38 -1 0
251
end_operator
begin_operator
observe p64
2
1 134
0 1
1
0 36 -1 0
251
end_operator
begin_operator
observe p66
2
1 135
0 1
1
0 34 -1 0
251
end_operator
begin_operator
observe p67
2
1 136
0 1
1
0 32 -1 0
251
end_operator
begin_operator
observe p68
2
1 137
0 1
1
0 30 -1 0
251
end_operator
begin_operator
observe p69
2
1 138
0 1
1
0 28 -1 0
251
end_operator
begin_operator
observe p7
2
1 139
0 1
1
0 26 -1 0
251
end_operator
begin_operator
observe p71
2
1 140
0 1
1
0 24 -1 0
251
end_operator
begin_operator
observe p72
2
1 141
0 1
1
0 22 -1 0
251
end_operator
begin_operator
observe p74
2
1 142
0 1
1
0 20 -1 0
251
end_operator
begin_operator
observe p8
2
1 143
0 1
1
0 18 -1 0
251
end_operator
begin_operator
observe p81
2
1 144
0 1
1
0 16 -1 0
251
end_operator
begin_operator
observe p84
2
1 145
0 1
1
0 14 -1 0
251
end_operator
begin_operator
observe p85
2
1 146
0 1
1
0 12 -1 0
251
end_operator
begin_operator
observe p88
2
1 147
0 1
1
0 10 -1 0
251
end_operator
begin_operator
observe p90
2
1 148
0 1
1
0 8 -1 0
251
end_operator
begin_operator
observe p95
2
1 149
0 1
1
0 6 -1 0
251
end_operator
begin_operator
observe p97
2
1 150
0 1
1
0 4 -1 0
251
end_operator
begin_operator
observe p99
2
1 151
0 1
1
0 2 -1 0
251
end_operator
0
